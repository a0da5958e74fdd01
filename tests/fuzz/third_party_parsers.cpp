// The third-party parsers the loaders call, compiled here from the same Debian headers the system
// libraries are built from, so that libFuzzer's coverage and the sanitizers see inside them. These
// definitions take precedence over libstb.so and libtinyobjloader.so in the fuzz executables.
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
