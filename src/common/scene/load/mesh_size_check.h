// The sizes a mesh file's header declares, held against the file's length before Assimp reads it, so
// that a count of 10^12 vertices is an error naming the file instead of an allocation Assimp attempts.
#pragma once
#include <string>

namespace rastray {

// Throws InputError naming `file` when the header of a binary STL (its triangle count), an OFF (its vertex
// and face counts) or a .glb (its total and chunk lengths) states more data than `bytes` holds, and when a
// PLY is not well formed (ply_structure_check.h) or a glTF's JSON holds what Assimp crashes on
// (gltf_check.h). `extension` is lower-case with its dot (".stl"); other files pass.
void check_declared_sizes(const std::string& bytes, const std::string& extension, const std::string& file);

}  // namespace rastray
