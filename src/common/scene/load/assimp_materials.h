// An Assimp scene's materials as ours (used by assimp_loader.cpp only; Assimp's headers stay in the .cpp).
// glTF 2.0: diffuse = baseColorFactor (linear RGB by the glTF spec, used as is) times baseColorTexture
// (sRGB-encoded by the spec, decoded to linear like every texture file, texture_file.h); alpha, metallic,
// roughness and emission are not read, and specular is 0. PLY, STL and OFF have no materials: their
// faces take the scene's default grey, as a bare OBJ without .mtl does.
#pragma once
#include <filesystem>
#include <vector>

#include "common/scene/scene.h"

struct aiScene;

namespace rastray {

// The scene material index of each of `ai`'s materials that `used` marks (the others get 0). Textures follow
// the OBJ path's policy: a missing file is a warning, a broken one an error, all within the texture memory limit.
std::vector<int> add_assimp_materials(const aiScene& ai, const std::vector<bool>& used,
                                      const std::filesystem::path& path, Scene& scene);

}  // namespace rastray
