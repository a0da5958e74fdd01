// rastray-import's mesh mode: Assimp reads one PLY, STL, OFF or glTF 2.0 file (through CheckedIOSystem), and
// its scene is flattened here into what mesh_reply.h carries: every node's instances with their transforms
// applied (the tree walked at most kMaxNodeDepth deep, no node its own ancestor), triangles only, numbers
// checked finite. Triangulated (OFF and PLY polygons) and checked by Assimp's own validation; vertices are
// not welded, so each file's vertex order is its own.
#pragma once
#include <filesystem>

#include "common/scene/load/mesh_reply.h"

namespace rastray {

// `read_materials`: the glTF's materials and textures too (else every triangle gets -1, the caller's
// material); `texture_bytes_used`: what the scene's textures already hold, for the texture memory limit.
// Throws InputError naming `path`.
ImportedMesh import_assimp_mesh(const std::filesystem::path& path, bool read_materials, uint64_t texture_bytes_used);

}  // namespace rastray
