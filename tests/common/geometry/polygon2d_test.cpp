// Convex polygon-polygon by separating axes, and point in convex polygon.
#include "common/geometry/polygon2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::convex_overlap_q;
using test::Rng;

TEST(GeometryPolygon2d, IsConvexHandCases) {
  using V = std::vector<glm::dvec2>;
  EXPECT_TRUE(is_convex_polygon(V{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_TRUE(is_convex_polygon(V{{0, 2}, {2, 2}, {2, 0}, {0, 0}}));  // clockwise
  EXPECT_TRUE(is_convex_polygon(V{{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}}));  // midpoint, repeats
  EXPECT_FALSE(is_convex_polygon(V{{0, 0}, {2, 1}, {4, 0}, {2, 6}}));  // a dart: one reflex corner
  EXPECT_FALSE(is_convex_polygon(V{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));  // an L
  EXPECT_FALSE(is_convex_polygon(V{{0, 0}, {2, 0}, {1, 0}, {0, 1}}));  // a spike folding back along an edge
  EXPECT_FALSE(is_convex_polygon(V{{0, 0}, {2, 2}, {2, 0}, {0, 2}}));  // a bow tie
  // A pentagram turns one way at every corner but winds twice.
  V star;
  for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5));
  EXPECT_FALSE(is_convex_polygon(star));
  EXPECT_FALSE(is_convex_polygon(V{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));  // flat
  EXPECT_FALSE(is_convex_polygon(V{{1, 1}, {1, 1}, {1, 1}}));  // a point
}

TEST(GeometryPolygon2d, HandCases) {
  const std::array<glm::dvec2, 4> square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  const std::array<glm::dvec2, 3> right{{{3, 0}, {5, 0}, {4, 2}}};
  auto r = convex_polygons_intersect(square, right);
  EXPECT_FALSE(r.overlap);
  EXPECT_EQ(r.polygon, 0);  // the witness: the square's edge 1, from (2,0) to (2,2)
  EXPECT_EQ(r.edge, 1);
  const std::array<glm::dvec2, 3> touching{{{2, 1}, {4, 0}, {4, 2}}};  // a vertex on the square's edge
  EXPECT_TRUE(convex_polygons_intersect(square, touching).overlap);
  const std::array<glm::dvec2, 4> inner{{{0.5, 0.5}, {1, 0.5}, {1, 1}, {0.5, 1}}};
  EXPECT_TRUE(convex_polygons_intersect(square, inner).overlap);  // containment
  const std::array<glm::dvec2, 4> cw{{{0, 2}, {2, 2}, {2, 0}, {0, 0}}};  // clockwise copy
  EXPECT_EQ(convex_polygon_winding(cw), -1);
  EXPECT_TRUE(convex_polygons_intersect(cw, touching).overlap);
  const std::array<glm::dvec2, 5> with_collinear{{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {2, 2}}};  // collinear + repeated
  EXPECT_EQ(convex_polygon_winding(with_collinear), 1);
  EXPECT_TRUE(point_in_convex_polygon({1, 0}, with_collinear));
  EXPECT_FALSE(point_in_convex_polygon({1, -1e-300}, with_collinear));
  const std::array<glm::dvec2, 3> flat{{{0, 3}, {1, 3}, {5, 3}}};  // a segment
  EXPECT_EQ(convex_polygon_winding(flat), 0);
  EXPECT_FALSE(convex_polygons_intersect(square, flat).overlap);
  const std::array<glm::dvec2, 3> flat_touch{{{1, 2}, {1, 3}, {1, 5}}};
  EXPECT_TRUE(convex_polygons_intersect(square, flat_touch).overlap);
}

// A random convex polygon: points on a circle (or an integer grid's hull), sorted by angle, with a
// collinear midpoint or a repeated vertex inserted now and then.
int random_convex(Rng& rng, glm::dvec2* out, bool grid) {
  int n = rng.integer(3, 7);
  glm::dvec2 c = grid ? rng.grid2(6) : rng.vec2(-1, 1);
  double r = grid ? 2 * rng.integer(1, 3) : rng.uniform(0.05, 1);
  double ang[8];
  for (int i = 0; i < n; ++i) ang[i] = rng.uniform(0, 6.283185307179586);
  std::sort(ang, ang + n);
  int m = 0;
  for (int i = 0; i < n; ++i) {
    glm::dvec2 p = c + r * glm::dvec2(std::cos(ang[i]), std::sin(ang[i]));
    if (grid) p = glm::round(p);
    if (m == 0 || p != out[m - 1]) out[m++] = p;
  }
  while (m > 1 && out[m - 1] == out[0]) --m;
  // Rounding (to the grid, or of cos/sin) can break convexity: keep the polygon only if no turn
  // between distinct consecutive vertices is reflex, decided exactly.
  int w = 0;
  for (int i = 0; i < m; ++i) {
    int o = test::sign_of(test::orient2d_q(out[i], out[(i + 1) % m], out[(i + 2) % m]));
    if (o != 0) {
      if (w == 0) w = o;
      if (o != w) return 0;
    }
  }
  if (m >= 2 && rng.integer(0, 3) == 0) {  // repeat a vertex
    int k = rng.integer(0, m - 1);
    for (int j = m; j > k; --j) out[j] = out[j - 1];
    ++m;
  }
  if (grid && m >= 2 && rng.integer(0, 2) == 0) {  // insert an exact collinear midpoint (even coordinates)
    glm::dvec2 mid = 0.5 * (out[0] + out[1]);
    if (mid == glm::round(mid)) {
      for (int k = m; k > 1; --k) out[k] = out[k - 1];
      out[1] = mid;
      ++m;
    }
  }
  return m;
}

TEST(GeometryPolygon2d, MatchExactRationals) {
  Rng rng(61);
  int disagree = 0, hits = 0, tested = 0, witness_bad = 0;
  for (int i = 0; i < 12000; ++i) {
    glm::dvec2 a[10], b[10];
    bool grid = i % 2;
    int na = random_convex(rng, a, grid), nb = random_convex(rng, b, grid);
    if (na < 1 || nb < 1) continue;
    ++tested;
    std::span<const glm::dvec2> sa(a, na), sb(b, nb);
    bool ref = convex_overlap_q(a, na, b, nb);
    hits += ref;
    ConvexOverlap r = convex_polygons_intersect(sa, sb);
    disagree += r.overlap != ref;
    if (!r.overlap && r.polygon >= 0) {  // the witness edge really has the other polygon strictly outside
      std::span<const glm::dvec2> own = r.polygon == 0 ? sa : sb, other = r.polygon == 0 ? sb : sa;
      glm::dvec2 p = own[r.edge], q = own[(r.edge + 1) % own.size()];
      int w = convex_polygon_winding(own);
      for (const auto& v : other) witness_bad += test::sign_of(test::orient2d_q(p, q, v)) * w >= 0;
    }
    glm::dvec2 pt = grid ? rng.grid2(8) : rng.vec2(-1.5, 1.5);
    disagree += point_in_convex_polygon(pt, sa) != convex_overlap_q(a, na, &pt, 1);
  }
  EXPECT_GT(tested, 6000);
  EXPECT_GT(hits, tested / 10);
  EXPECT_EQ(disagree, 0);
  EXPECT_EQ(witness_bad, 0);
}

}  // namespace
}  // namespace rastray::geometry
