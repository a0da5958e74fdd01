// The edge-function variants (edge_arithmetic.h): exact integer and antisymmetric double are watertight on
// edges through pixel centres, plain float is not; snapping, guard values and the top-left rule in fixed point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "raster/edge_arithmetic.h"
#include "raster/triangle_setup.h"
#include "support/scenes.h"

namespace rastray::raster {
namespace {

// Strips of triangles whose slanted edges run through pixel centres while their vertices sit at thirds of a
// pixel, which no binary format holds: V(k, r) = P(k, r) + (1, 2) / 3 with P(k, r) = (0.5 + 3k + 2r, 0.5 + 4r)
// a pixel centre. The edge V(k, r) -> V(k, r+1), direction (2, 4), passes through the centre P(k, r) + (1, 2),
// the quad diagonal V(k+1, r) -> V(k, r+1), direction (-1, 4), through P(k, r) + (3, 2). Rounded to float,
// the vertices leave those centres within ~1e-5 px of the edges, as close as float's own rounding of the
// edge function. Reaches past the screen on all sides.
std::vector<RasterTriangle> thirds_strips(int n) {
  auto v = [](int k, int r) { return glm::dvec3(0.5 + 3 * k + 2 * r + 1.0 / 3, 0.5 + 4 * r + 2.0 / 3, 0); };
  std::vector<RasterTriangle> tris;
  const int rows = n / 4 + 2, cols = n / 3 + 2;
  for (int r = -1; r < rows; ++r) {
    for (int k = -r - 2; k < cols; ++k) {
      tris.push_back({{v(k, r), v(k, r + 1), v(k + 1, r)}, uint32_t(tris.size())});
      tris.push_back({{v(k + 1, r), v(k, r + 1), v(k + 1, r + 1)}, uint32_t(tris.size())});
    }
  }
  return tris;
}

struct Counts {
  size_t holes = 0, doubles = 0;
};
Counts count_coverage(int n, const std::vector<RasterTriangle>& tris, const PixelRules& rules) {
  CameraFrame view = test::pixel_camera(n);
  std::vector<int> count(size_t(n) * n, 0);
  for (const RasterTriangle& t : tris) {
    ScreenTriangle st[2];
    int made = setup_triangle(t, t.prim, view, st, rules);
    for (int k = 0; k < made; ++k)
      for (int y = st[k].y0; y <= st[k].y1; ++y)
        for (int x = st[k].x0; x <= st[k].x1; ++x)
          count[size_t(y) * n + x] += coverage(st[k], {x + 0.5, y + 0.5}, rules.edges).inside;
  }
  Counts c;
  for (int k : count) {
    c.holes += k == 0;
    c.doubles += k > 1;
  }
  return c;
}

// Exact double (antisymmetric) and both fixed-point variants cover each pixel centre once on the strips
// (n^2 / 6 centres lie on their edges). Float evaluates each shared edge from a different end on each side
// and rounds differently, so where a centre is within rounding of an edge both sides or neither may claim
// it: printed, and asserted to happen at all (the arithmetic is deterministic: IEEE float, no FMA).
TEST(RasterEdgeArithmetic, ExactVariantsWatertightFloatCracks) {
  const int n = 256;
  std::vector<RasterTriangle> tris = thirds_strips(n);
  for (EdgeFunctions e : {EdgeFunctions::Double, EdgeFunctions::Fixed4, EdgeFunctions::Fixed8}) {
    PixelRules rules;
    rules.edges = e;
    Counts c = count_coverage(n, tris, rules);
    EXPECT_EQ(c.holes, 0u) << int(e);
    EXPECT_EQ(c.doubles, 0u) << int(e);
  }
  PixelRules f;
  f.edges = EdgeFunctions::Float;
  Counts c = count_coverage(n, tris, f);
  std::printf("thirds strips at %dx%d, float edges: %zu holes, %zu double hits (%d centres on edges)\n", n, n, c.holes,
              c.doubles, n * n / 6);
  EXPECT_GT(c.holes + c.doubles, 0u);
}

// Fixed point snaps to the grid: 1/16 or 1/256 pixel, nearest (ties to even), and pixel centres are on it.
TEST(RasterEdgeArithmetic, SnapsToTheSubPixelGrid) {
  EXPECT_EQ(snap_to_grid(10.0 + 1.0 / 3, 4), 10.0 + 5.0 / 16);
  EXPECT_EQ(snap_to_grid(10.0 + 1.0 / 3, 8), 10.0 + 85.0 / 256);
  EXPECT_EQ(snap_to_grid(-0.03, 4), -0.0);
  EXPECT_EQ(snap_to_grid(7.5, 4), 7.5);
  // Exact integer value: twice the signed area of (0,0) (3,0) (0,2), and zero on the edge.
  EXPECT_EQ(edge_function_fixed({0, 0}, {3, 0}, {0, 2}, 8), 6.0 * 256 * 256);
  EXPECT_EQ(edge_function_fixed({0.5, 0.5}, {4.5, 2.5}, {2.5, 1.5}, 8), 0.0);
  // Products past 2^63 take the 128-bit path and keep the sign and the antisymmetry.
  glm::dvec2 a{-3e12, 1.5}, b{2e12, 2.5}, p{0.5, 0.5};
  double e = edge_function_fixed(a, b, p, 8), back = edge_function_fixed(b, a, p, 8);
  EXPECT_LT(e, 0);
  EXPECT_EQ(e, -back);
}

// The top-left rule in fixed point: two triangles sharing the diagonal of a 5 x 5 square on pixel centres get
// 15 + 10 pixels with the rule, and the 6 centres on the diagonal are counted by both without it.
TEST(RasterEdgeArithmetic, TopLeftRuleInFixedPoint) {
  const int n = 6;
  std::vector<RasterTriangle> tris = {{{{0.5, 0.5, 0}, {5.5, 0.5, 0}, {5.5, 5.5, 0}}, 0},
                                      {{{0.5, 0.5, 0}, {5.5, 5.5, 0}, {0.5, 5.5, 0}}, 1}};
  PixelRules rules;
  rules.edges = EdgeFunctions::Fixed8;
  Counts on = count_coverage(n, tris, rules);
  EXPECT_EQ(on.doubles, 0u);
  EXPECT_EQ(on.holes, size_t(n * n - 25));
  rules.top_left = false;
  Counts off = count_coverage(n, tris, rules);
  EXPECT_EQ(off.doubles, 6u);  // (0.5, 0.5) ... (5.5, 5.5)
  EXPECT_EQ(off.holes, size_t(n * n - 36));  // the bottom and right edges now count too: all 36 centres
}

}  // namespace
}  // namespace rastray::raster
