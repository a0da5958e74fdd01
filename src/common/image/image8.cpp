#include "common/image/image8.h"

#include <algorithm>
#include <cstring>

namespace rastray {

Image8::Image8(int w, int h, glm::u8vec3 fill) : width(w), height(h), rgb(size_t(w) * h * 3) {
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

glm::u8vec3 Image8::get(int x, int y) const {
  size_t o = offset(x, y);
  return {rgb[o], rgb[o + 1], rgb[o + 2]};
}

void Image8::set(int x, int y, glm::u8vec3 c) {
  if (!contains(x, y)) return;
  size_t o = offset(x, y);
  rgb[o] = c.r;
  rgb[o + 1] = c.g;
  rgb[o + 2] = c.b;
}

void Image8::fill_rect(int x, int y, int w, int h, glm::u8vec3 c) {
  int x0 = std::max(x, 0), y0 = std::max(y, 0);
  int x1 = std::min(x + w, width), y1 = std::min(y + h, height);
  for (int py = y0; py < y1; ++py)
    for (int px = x0; px < x1; ++px) set(px, py, c);
}

void Image8::blit(const Image8& src, int x, int y) {
  int x0 = std::max(0, -x), y0 = std::max(0, -y);
  int x1 = std::min(src.width, width - x), y1 = std::min(src.height, height - y);
  if (x1 <= x0) return;
  for (int sy = y0; sy < y1; ++sy)
    std::memcpy(&rgb[offset(x + x0, y + sy)], &src.rgb[src.offset(x0, sy)], size_t(x1 - x0) * 3);
}

Image8 drop_alpha(const ImageRGBA8& image) {
  Image8 out(image.width, image.height);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = image.rgba[i * 4 + c];
  return out;
}

}  // namespace rastray
