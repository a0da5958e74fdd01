#include "common/scene/procedural_texture.h"

#include <cmath>

namespace rastray {

Texture checker_texture(int size, int squares, glm::vec3 a, glm::vec3 b) {
  Texture t;
  t.name = "checker";
  t.width = t.height = size;
  t.texels.resize(size_t(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      t.texels[size_t(y) * size + x] = ((x * squares / size + y * squares / size) % 2) ? b : a;
  return t;
}

Texture uv_grid_texture(int size, int cells) {
  Texture t;
  t.name = "uv_grid";
  t.width = t.height = size;
  t.texels.resize(size_t(size) * size);
  int line = std::max(1, size / (cells * 16));
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      float u = (x + 0.5f) / size, v = 1.0f - (y + 0.5f) / size;
      // Hue around the colour wheel with u, darker toward v = 0.
      glm::vec3 hue = glm::clamp(glm::abs(glm::mod(u * 6.0f + glm::vec3(0, 4, 2), 6.0f) - 3.0f) - 1.0f, 0.0f, 1.0f);
      glm::vec3 c = glm::mix(glm::vec3(1), hue, 0.6f) * (0.35f + 0.65f * v);
      bool on_line = (x % (size / cells)) < line || (y % (size / cells)) < line;
      t.texels[size_t(y) * size + x] = on_line ? glm::vec3(0.02f) : c;
    }
  }
  return t;
}

}  // namespace rastray
