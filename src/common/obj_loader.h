// OBJ + MTL through tinyobjloader: polygons triangulated, missing normals computed, missing UVs allowed.
#pragma once
#include <filesystem>

#include "common/scene.h"

namespace rastray {

// Appends the OBJ at `path` to `scene`, transformed by to_world. Its .mtl materials and map_Kd textures
// join the scene's; material_override >= 0 replaces them all. Throws InputError on bad input.
void append_obj(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world, int material_override);

// Loads an image file (PNG, JPEG, ...) as a texture in linear RGB; throws InputError.
Texture load_texture_file(const std::filesystem::path& path);

}  // namespace rastray
