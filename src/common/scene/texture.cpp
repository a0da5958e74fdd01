#include "common/scene/texture.h"

#include <cmath>

namespace rastray {

namespace {
int wrap(int i, int n) {
  int m = i % n;
  return m < 0 ? m + n : m;
}
}  // namespace

glm::vec3 Texture::sample(glm::vec2 uv, TextureFilter filter) const {
  // A non-finite uv (no loader makes one, but interpolation over a degenerate triangle could) samples the
  // corner: converting NaN to int below would be undefined.
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = glm::vec2(0);
  // Texel space: u right, v up, so row = (1 - v) * height.
  float fx = (uv.x - std::floor(uv.x)) * width;
  float fy = (1.0f - (uv.y - std::floor(uv.y))) * height;
  if (filter == TextureFilter::Nearest) {
    return texel(wrap(int(std::floor(fx)), width), wrap(int(std::floor(fy)), height));
  }
  // Bilinear: blend the four texels whose centres surround the sample.
  float sx = fx - 0.5f, sy = fy - 0.5f;
  int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
  float ax = sx - x0, ay = sy - y0;
  glm::vec3 top = glm::mix(texel(wrap(x0, width), wrap(y0, height)), texel(wrap(x0 + 1, width), wrap(y0, height)), ax);
  glm::vec3 bottom =
      glm::mix(texel(wrap(x0, width), wrap(y0 + 1, height)), texel(wrap(x0 + 1, width), wrap(y0 + 1, height)), ax);
  return glm::mix(top, bottom, ay);
}

}  // namespace rastray
