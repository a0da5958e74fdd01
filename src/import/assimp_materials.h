// An Assimp scene's materials as rastray-import hands them back (mesh_reply.h), used by assimp_mesh.cpp only.
// glTF 2.0: diffuse = baseColorFactor (linear RGB by the glTF spec, used as is) times baseColorTexture
// (sRGB-encoded by the spec; sent as 8-bit sRGB and made linear by rastray like every texture file,
// texture_file.h); alpha, metallic, roughness and emission are not read, and specular is 0. PLY, STL and
// OFF have no materials: their faces take the scene's default grey, as a bare OBJ without .mtl does.
#pragma once
#include <filesystem>
#include <vector>

#include "common/scene/load/mesh_reply.h"

struct aiScene;

namespace rastray {

// The imported material index of each of `ai`'s materials that `used` marks (the others get -1), appended to
// out.materials, with their textures in out.textures. Textures follow the OBJ path's policy: a missing file is
// a warning, a broken one an error, all within the texture memory limit with `texture_bytes_used` spent.
std::vector<int> add_assimp_materials(const aiScene& ai, const std::vector<bool>& used,
                                      const std::filesystem::path& path, uint64_t texture_bytes_used,
                                      ImportedMesh& out);

}  // namespace rastray
