// The images rastray reads and writes: 8-bit RGB, 8-bit RGBA (as read from a PNG) and eye-space depth.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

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
  void set(int x, int y, glm::u8vec3 c);  // ignores pixels outside the image
  void fill_rect(int x, int y, int w, int h, glm::u8vec3 c);  // clipped to the image
  void blit(const Image8& src, int x, int y);  // copies src with its top-left at (x, y), clipped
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

Image8 drop_alpha(const ImageRGBA8& image);

}  // namespace rastray
