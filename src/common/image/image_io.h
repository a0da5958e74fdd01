// Images and depth files: 8-bit sRGB PNG in and out, depth as PFM or EXR (by extension).
// Every write goes to a hidden staging folder beside the target and is renamed into place,
// so a failed write never leaves a half-written file. Bad files throw rastray::InputError.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>
#include <glm/glm.hpp>

#include "common/image/framebuffer.h"

namespace rastray {

// 8-bit RGB, row 0 at the top, 3 bytes per pixel.
struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;

  Image8() = default;
  Image8(int w, int h, glm::u8vec3 fill = glm::u8vec3(0));

  size_t offset(int x, int y) const { return (size_t(y) * width + x) * 3; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  glm::u8vec3 get(int x, int y) const;
  void set(int x, int y, glm::u8vec3 c);                  // ignores pixels outside the image
  void fill_rect(int x, int y, int w, int h, glm::u8vec3 c);  // clipped to the image
  void blit(const Image8& src, int x, int y);             // copies src with its top-left at (x, y), clipped
};

// 8-bit RGBA as read from a PNG, row 0 at the top, 4 bytes per pixel.
struct ImageRGBA8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// Eye-space depth, row 0 at the top, +inf where nothing was hit.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> depth;
};

// Largest image accepted from a file header (2^28 pixels), checked before allocating.
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 28;

// Linear [0,1] -> 8-bit sRGB (IEC 61966-2-1 transfer function, clamped, rounded; NaN -> 0).
uint8_t srgb_encode(float linear);
// 8-bit sRGB -> linear [0,1] (inverse transfer function).
float srgb_decode(uint8_t encoded);

Image8 encode_srgb(int width, int height, const std::vector<glm::vec3>& linear_rgb);
Image8 encode_srgb(const FrameBuffer& fb);
Image8 drop_alpha(const ImageRGBA8& image);
DepthImage depth_image(const FrameBuffer& fb);

// PNG. Writing linear colour encodes it to sRGB first.
void write_png(const std::filesystem::path& path, const Image8& image);
void write_png(const std::filesystem::path& path, const ImageRGBA8& image);
void write_png(const std::filesystem::path& path, int width, int height,
               const std::vector<glm::vec3>& linear_rgb);
ImageRGBA8 read_png(const std::filesystem::path& path);  // any PNG, converted to 8-bit RGBA

// Depth: ".pfm" (grayscale "Pf", little-endian, bottom row first) or ".exr" (one FLOAT channel "Z").
void write_depth(const std::filesystem::path& path, const DepthImage& depth);
DepthImage read_depth(const std::filesystem::path& path);
void write_pfm(const std::filesystem::path& path, const DepthImage& depth);
DepthImage read_pfm(const std::filesystem::path& path);  // accepts either byte order
void write_exr(const std::filesystem::path& path, const DepthImage& depth);
DepthImage read_exr(const std::filesystem::path& path);  // channel "Z", else "R"/"Y", else the only one

// The bytes of a PNG, and of a depth file in the format `path`'s extension names (.pfm or .exr), for
// writing several files as one result set (common/util/output_set.h).
std::vector<uint8_t> png_bytes(const Image8& image);
std::vector<uint8_t> depth_bytes(const std::filesystem::path& path, const DepthImage& depth);

// A result set of one file (common/util/output_set.h): written in full to a hidden staging folder beside
// `path`, then renamed over it. A missing or unwritable folder is an InputError; a failure while
// writing (a full disk) is a runtime_error; either way `path` is left as it was.
void write_file_atomically(const std::filesystem::path& path, const void* data, size_t size);

}  // namespace rastray
