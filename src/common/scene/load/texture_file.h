// Image files as textures (stb_image: PNG, JPEG, BMP, TGA, ...), in linear RGB.
//
// The policy, the same for OBJ materials (map_Kd) and JSON scenes ("texture": "file.png"):
// - only the textures of materials some triangle or sphere uses are read at all;
// - a texture that is missing or cannot be read (permissions) is a warning, and the material keeps
//   its diffuse colour: a lost file should not stop a class, and the geometry is still right;
// - a texture that is there but broken (corrupt, 0x0, larger than kMaxTextureSide on a side, or not
//   a regular file) is an error: the file needs fixing, and a picture without it would look intended;
// - all of one scene's textures together hold at most kMaxTextureBytes of texels, checked from the
//   image headers before anything is decoded: the texture that would pass it is an error.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image8.h"
#include "common/scene/texture.h"
#include "common/util/memory_budget.h"

namespace rastray {

inline constexpr int kMaxTextureSide = 8192;
// Texels are linear RGB floats, 12 bytes each: one 8192x8192 texture (768 MiB) fits, two do not;
// about 21 of 2048x2048 (48 MiB each).
inline constexpr uint64_t kTextureBytesPerTexel = 3 * sizeof(float);
inline constexpr uint64_t kMaxTextureBytes = 1ull << 30;

// Loads an image file as a texture in linear RGB; throws InputError for every problem. The header checks run
// here; the decoding runs in rastray-import (image_decoder.h).
Texture load_texture_file(const std::filesystem::path& path);

// The width and height an image file states, after every check load_texture_file makes before decoding.
struct ImageSize {
  int width = 0, height = 0;
};
ImageSize texture_file_size(const std::filesystem::path& path);

// The same for an image held in memory (a texture embedded in a .glb or a data: URI), `name` naming it
// in messages: its size after the checks.
ImageSize texture_bytes_size(const std::string& bytes, const std::string& name);

// In rastray-import only (which is the sandbox already): the same checks, then stb_image in this process,
// giving 8-bit sRGB pixels; for a glTF's textures, read by the mesh importer.
Image8 load_texture_file_here(const std::filesystem::path& path);
Image8 decode_texture_bytes_here(const std::string& bytes, const std::string& name);

// 8-bit sRGB pixels as a texture in linear RGB (IEC 61966-2-1).
Texture linear_texture(const std::string& name, const Image8& srgb);

// The texel memory of textures already loaded.
uint64_t texture_bytes(const std::vector<Texture>& textures);

// Throws InputError naming `what` (a file, or a JSON field) when a width x height texture on top of
// `used` bytes of textures passes kMaxTextureBytes; else returns the new total.
uint64_t charge_texture(uint64_t used, long long width, long long height, const std::string& what);

// The textures a scene is about to decode, checked one by one against the run's memory budget (on top of what
// it holds): their float texels, and the decoding of the largest (its file, stb's 8-bit pixels and a PNG's
// inflated rows, kTextureDecodeBytesPerTexel a texel at most). From the headers, before anything is decoded.
inline constexpr uint64_t kTextureDecodeBytesPerTexel = 8;
class TextureBudget {
 public:
  TextureBudget(const MemoryBudget& budget, uint64_t held) : budget_(budget), held_(held) {}
  // Throws InputError naming `what` when a width x height texture from a file of `file_bytes` does not fit.
  void charge(long long width, long long height, uint64_t file_bytes, const std::string& what);

 private:
  MemoryBudget budget_;
  uint64_t held_ = 0, texels_ = 0, decode_ = 0;
};
// A file's size for the charge (0 when it cannot be had: reading it then says why).
uint64_t file_bytes_of(const std::filesystem::path& path);

// Why an optional texture file cannot be used, as a warning starting with `used_by` (e.g.
// "scene.json: materials.wood"), or nullopt when it is there (a broken file is still an error later).
std::optional<std::string> missing_texture_warning(const std::filesystem::path& path, const std::string& used_by);

}  // namespace rastray
