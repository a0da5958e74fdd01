// A PLY file's structure checked before Assimp reads it: Assimp 5.2 reads a header cut short forever and
// crashes on a header whose end_header is not a line of its own (both found by tests/badinput's
// truncation sweep), so only a PLY that passes here reaches it.
#pragma once
#include <string>

namespace rastray {

// Throws InputError naming `file` and what is wrong when `bytes` (a file starting with "ply") is not a
// well-formed PLY: "ply", a format line, element and property lines of PLY types, an end_header line;
// the body holds every element the header declares (text: enough numbers; binary: enough bytes, list
// lengths read), and every face has at least 3 vertex indices, all within the vertex count.
void check_ply_structure(const std::string& bytes, const std::string& file);

}  // namespace rastray
