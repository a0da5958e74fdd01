// The top-left fill rule, shown with ASCII micro-images (one character per pixel, row 0 on top).
#include <gtest/gtest.h>

#include <string>

#include "common/image/framebuffer.h"
#include "raster/triangle_setup.h"
#include "support/scenes.h"

namespace rastray::raster {
namespace {

// Rasterizes triangles (screen-space corners, z = 0) and draws each pixel as the digit of the triangle that
// covers it ('.' none, '#' more than one).
std::string draw(int n, const std::vector<std::array<glm::dvec2, 3>>& tris) {
  CameraFrame view = test::pixel_camera(n);
  std::vector<int> owner(n * n, -1);
  for (size_t t = 0; t < tris.size(); ++t) {
    RasterTriangle rt{{glm::dvec3(tris[t][0], 0), glm::dvec3(tris[t][1], 0), glm::dvec3(tris[t][2], 0)}, uint32_t(t)};
    ScreenTriangle st[2];
    int made = setup_triangle(rt, uint32_t(t), view, st);
    for (int k = 0; k < made; ++k)
      for (int y = st[k].y0; y <= st[k].y1; ++y)
        for (int x = st[k].x0; x <= st[k].x1; ++x)
          if (coverage(st[k], {x + 0.5, y + 0.5}).inside) owner[y * n + x] = owner[y * n + x] == -1 ? int(t) : 99;
  }
  std::string out;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x)
      out += owner[y * n + x] < 0 ? '.' : owner[y * n + x] == 99 ? '#' : char('0' + owner[y * n + x]);
    out += y + 1 < n ? " " : "";
  }
  return out;
}

TEST(RasterFillRule, ScreenMatchesWorldWithPixelCamera) {
  // Centres on the top and left edges count, those on the hypotenuse (a bottom-right edge) do not.
  EXPECT_EQ(draw(4, {{glm::dvec2(0.5, 0.5), glm::dvec2(3.5, 0.5), glm::dvec2(0.5, 3.5)}}), "000. 00.. 0... ....");
}

// Two triangles sharing the diagonal of a 5 x 5 square whose corners sit on pixel centres: every centre on
// the shared diagonal goes to exactly one of them, and so do the centres on the outer edges by the rule
// (top and left edges in, bottom and right out): 15 + 10 pixels, as Direct3D gives (docs/stiff_cases.md, case 20).
TEST(RasterFillRule, SharedDiagonalDrawnOnce) {
  std::string img = draw(6, {{glm::dvec2(0.5, 0.5), glm::dvec2(5.5, 0.5), glm::dvec2(5.5, 5.5)},
                             {glm::dvec2(0.5, 0.5), glm::dvec2(5.5, 5.5), glm::dvec2(0.5, 5.5)}});
  EXPECT_EQ(img, "00000. 10000. 11000. 11100. 11110. ......");
  EXPECT_EQ(std::count(img.begin(), img.end(), '0'), 15);
  EXPECT_EQ(std::count(img.begin(), img.end(), '1'), 10);
  EXPECT_EQ(std::count(img.begin(), img.end(), '#'), 0);
}

// A fan of triangles around a vertex that is itself a pixel centre: that pixel is drawn exactly once.
TEST(RasterFillRule, SharedVertexDrawnOnce) {
  glm::dvec2 c(2.5, 2.5);
  std::string img = draw(5, {{c, glm::dvec2(0, 0), glm::dvec2(5, 0)},
                             {c, glm::dvec2(5, 0), glm::dvec2(5, 5)},
                             {c, glm::dvec2(5, 5), glm::dvec2(0, 5)},
                             {c, glm::dvec2(0, 5), glm::dvec2(0, 0)}});
  EXPECT_EQ(std::count(img.begin(), img.end(), '#'), 0) << img;
  EXPECT_EQ(std::count(img.begin(), img.end(), '.'), 0) << img;
}

// Winding does not matter: the same triangle drawn clockwise and counter-clockwise covers the same pixels.
TEST(RasterFillRule, WindingIndependent) {
  EXPECT_EQ(draw(6, {{glm::dvec2(0.5, 0.5), glm::dvec2(5.5, 0.5), glm::dvec2(5.5, 5.5)}}),
            draw(6, {{glm::dvec2(0.5, 0.5), glm::dvec2(5.5, 5.5), glm::dvec2(5.5, 0.5)}}));
}

}  // namespace
}  // namespace rastray::raster
