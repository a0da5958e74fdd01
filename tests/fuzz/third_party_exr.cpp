// tinyexr compiled here from the Debian header, instrumented like the rest of the fuzz build (see
// third_party_parsers.cpp); these definitions take precedence over libtinyexr.so in fuzz_exr.
#define TINYEXR_IMPLEMENTATION
#include <tinyexr.h>
