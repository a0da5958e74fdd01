#include "common/image/srgb.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rastray {

namespace {

// IEC 61966-2-1 by its formula: a linear segment near black, then a 1/2.4 power curve; rounded to 8 bits.
uint8_t srgb_encode_by_formula(float linear) {
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  double c = linear <= 0.0031308f ? 12.92 * linear : 1.055 * std::pow(double(linear), 1.0 / 2.4) - 0.055;
  return uint8_t(std::lround(c * 255.0));
}

// The 255 decision points of the formula: step[k] is the smallest float that encodes to k + 1 or more.
// Found by bisection on the float's bit pattern (the formula is monotonic), so a lookup gives exactly the
// formula's byte for every float, at 8 comparisons instead of a pow (a 512x512 frame: 786 k of them).
std::array<float, 255> srgb_steps() {
  std::array<float, 255> step{};
  for (int k = 0; k < 255; ++k) {
    uint32_t lo = 0, hi = std::bit_cast<uint32_t>(1.0f);  // encode(lo) <= k < k + 1 <= encode(hi)
    while (hi - lo > 1) {
      uint32_t mid = lo + (hi - lo) / 2;
      if (srgb_encode_by_formula(std::bit_cast<float>(mid)) > k)
        hi = mid;
      else
        lo = mid;
    }
    step[k] = std::bit_cast<float>(hi);
  }
  return step;
}

}  // namespace

uint8_t srgb_encode(float linear) {
  static const std::array<float, 255> steps = srgb_steps();  // a constant, computed once on first use
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  return uint8_t(std::upper_bound(steps.begin(), steps.end(), linear) - steps.begin());
}

float srgb_decode(uint8_t encoded) {
  double c = encoded / 255.0;
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

Image8 encode_srgb(int width, int height, std::span<const glm::vec3> linear_rgb) {
  if (width < 0 || height < 0 || linear_rgb.size() != size_t(width) * height)
    throw std::invalid_argument("encode_srgb: colour buffer does not match " + std::to_string(width) + "x" +
                                std::to_string(height));
  Image8 image(width, height);
  for (size_t i = 0; i < size_t(width) * height; ++i)
    for (int c = 0; c < 3; ++c) image.rgb[i * 3 + c] = srgb_encode(linear_rgb[i][c]);
  return image;
}

Image8 encode_srgb(const FrameBuffer& fb) { return encode_srgb(fb.width, fb.height, fb.color); }

}  // namespace rastray
