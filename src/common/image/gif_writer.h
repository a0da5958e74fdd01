// Animated GIF (GIF89a), dependency-free: each frame with its own 256-colour palette (median cut), LZW-coded,
// looping forever. For the stepping slides (`rastray step --gif`).
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/image/image_io.h"

namespace rastray {

class GifEncoder {
 public:
  // `exact` colours (at most 64) keep a palette entry of their own in every frame: overlays and text stay crisp.
  GifEncoder(int width, int height, std::vector<glm::u8vec3> exact = {});
  // Appends a frame shown for delay_cs hundredths of a second; it must be width x height.
  void add_frame(const Image8& frame, int delay_cs);
  // The whole file, trailer included; the encoder is spent afterwards.
  std::vector<uint8_t> finish();
  int frames() const { return frames_; }

 private:
  int width_, height_;
  std::vector<glm::u8vec3> exact_;
  std::vector<uint8_t> out_;
  int frames_ = 0;
};

// The palette and the index of every pixel: exact colours first, then median-cut boxes of the rest.
struct IndexedImage {
  std::vector<glm::u8vec3> palette;  // at most 256
  std::vector<uint8_t> index;  // per pixel, row 0 first
};
IndexedImage quantize(const Image8& image, const std::vector<glm::u8vec3>& exact);

// GIF's variable-length LZW (minimum code size 8) of 8-bit indices, as data sub-blocks with their terminator.
std::vector<uint8_t> gif_lzw(const std::vector<uint8_t>& indices);

}  // namespace rastray
