// Texture sampling: wrap-around, the two filters, and inputs no loader makes but arithmetic can.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/scene/texture.h"

namespace rastray {
namespace {

// 2x2: red, green on top; blue, white below.
Texture four_texels() {
  Texture t;
  t.width = t.height = 2;
  t.texels = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  return t;
}

TEST(Texture, NearestPicksTheTexelAndWraps) {
  Texture t = four_texels();
  EXPECT_EQ(t.sample({0.25f, 0.75f}, TextureFilter::Nearest), glm::vec3(1, 0, 0));  // top left (v up)
  EXPECT_EQ(t.sample({0.75f, 0.25f}, TextureFilter::Nearest), glm::vec3(1, 1, 1));  // bottom right
  EXPECT_EQ(t.sample({1.25f, -0.75f}, TextureFilter::Nearest),
            glm::vec3(0, 0, 1));  // wrapped to (0.25, 0.25): bottom left
}

// NaN or infinite uv: a finite texel, whichever filter (the float-to-int conversion would be undefined).
TEST(Texture, NonFiniteUvSamplesAFiniteTexel) {
  Texture t = four_texels();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (glm::vec2 uv : {glm::vec2(nan, 0.5f), glm::vec2(0.5f, nan), glm::vec2(inf, 0.5f), glm::vec2(-inf, -inf)})
    for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear}) {
      glm::vec3 c = t.sample(uv, f);
      EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
    }
}

}  // namespace
}  // namespace rastray
