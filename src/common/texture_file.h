// Image files as textures (stb_image: PNG, JPEG, BMP, TGA, ...), in linear RGB.
//
// The policy, the same for OBJ materials (map_Kd) and JSON scenes ("texture": "file.png"):
// - a texture that is missing or cannot be read (permissions) is a warning, and the material keeps
//   its diffuse colour: a lost file should not stop a class, and the geometry is still right;
// - a texture that is there but broken (corrupt, 0x0, larger than kMaxTextureSide on a side, or not
//   a regular file) is an error: the file needs fixing, and a picture without it would look intended.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/texture.h"

namespace rastray {

inline constexpr int kMaxTextureSide = 8192;

// Loads an image file as a texture in linear RGB; throws InputError for every problem.
Texture load_texture_file(const std::filesystem::path& path);

// As load_texture_file, but a missing or unreadable file adds one warning to `warnings` (starting
// with `used_by`, e.g. "scene.json: materials.wood") and gives nullopt; a broken file still throws.
std::optional<Texture> load_optional_texture(const std::filesystem::path& path, const std::string& used_by,
                                             std::vector<std::string>& warnings);

}  // namespace rastray
