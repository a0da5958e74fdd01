// A PNG's chunk structure, checked before stb_image decodes it. stb_image grows its buffer to what an
// IDAT chunk's length field claims before reading it, so a 95-byte file claiming 2 GB made it
// allocate 2 GB; a file whose chunks do not fit in it is truncated or corrupt, and refused here.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace rastray {

// "" when the bytes start with the PNG signature and every chunk up to IEND fits in them;
// else what is wrong, e.g. "truncated PNG: the IDAT chunk at byte 33 needs 2046820352 + 4 bytes (data and CRC), the file has 2 left".
std::string png_structure_problem(const uint8_t* bytes, size_t size);

}  // namespace rastray
