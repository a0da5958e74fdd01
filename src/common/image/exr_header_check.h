// An EXR header's attributes, checked before tinyexr parses them. tinyexr 1.0.1 reads a "tiles"
// attribute as 9 bytes whatever its stated size, and a "name" or "type" string up to a NUL that may
// not be there: both read past the end of a heap buffer on a 58-byte file (found by fuzz_exr).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace rastray {

// "" when the header's attributes are well formed as far as tinyexr trusts them; else what is wrong,
// e.g. "bad EXR header: the tiles attribute has 2 bytes, expected 9". Only a single-part header is
// walked; multi-part and deep files are refused by the reader itself.
std::string exr_header_problem(const uint8_t* bytes, size_t size);

}  // namespace rastray
