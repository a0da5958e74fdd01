// An RGB texture in linear float, sampled with wrap-around UVs (v = 0 at the bottom row).
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace rastray {

enum class TextureFilter { Nearest, Bilinear };

struct Texture {
  std::string name;
  int width = 0, height = 0;
  std::vector<glm::vec3> texels;  // linear RGB, row 0 at the top

  glm::vec3 texel(int x, int y) const { return texels[size_t(y) * width + x]; }
  glm::vec3 sample(glm::vec2 uv, TextureFilter filter) const;
};

}  // namespace rastray
