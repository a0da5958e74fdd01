// 2D point in triangle and triangle-triangle (docs/stiff_cases.md, case 7).
#include "common/geometry/triangle2d.h"

#include <gtest/gtest.h>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::convex_overlap_q;
using test::point_in_triangle_q;
using test::Rng;

TEST(GeometryTriangle2d, PointHandCases) {
  glm::dvec2 a(0, 0), b(4, 0), c(0, 4);
  EXPECT_TRUE(point_in_triangle_2d({1, 1}, a, b, c));
  EXPECT_TRUE(point_in_triangle_2d({1, 1}, a, c, b));    // either winding
  EXPECT_TRUE(point_in_triangle_2d({2, 2}, a, b, c));    // on the hypotenuse
  EXPECT_TRUE(point_in_triangle_2d({0, 0}, a, b, c));    // on a vertex
  EXPECT_FALSE(point_in_triangle_2d({2, std::nextafter(2.0, 3.0)}, a, b, c));
  EXPECT_FALSE(point_in_triangle_2d({-1, 1}, a, b, c));
  EXPECT_FALSE(point_strictly_in_triangle_2d({2, 2}, a, b, c));
  EXPECT_TRUE(point_strictly_in_triangle_2d({1, 1}, a, b, c));
  // Degenerate triangle: its segment hull.
  EXPECT_TRUE(point_in_triangle_2d({1, 1}, {0, 0}, {2, 2}, {3, 3}));
  EXPECT_FALSE(point_in_triangle_2d({4, 4}, {0, 0}, {2, 2}, {3, 3}));
  EXPECT_FALSE(point_in_triangle_2d({1, 1.5}, {0, 0}, {2, 2}, {3, 3}));
}

TEST(GeometryTriangle2d, TriangleHandCases) {
  glm::dvec2 a(0, 0), b(4, 0), c(0, 4);
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {1, 1}, {2, 1}, {1, 2}));     // one inside the other: no edge meets
  EXPECT_TRUE(triangles_intersect_2d({1, 1}, {2, 1}, {1, 2}, a, b, c));     // and the other way round
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {4, 0}, {0, 4}, {4, 4}));     // sharing an edge
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {4, 0}, {5, 0}, {5, 1}));     // sharing a vertex
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {2, 2}, {3, 3}, {2, 5}));     // a vertex on an edge
  EXPECT_FALSE(triangles_intersect_2d(a, b, c, {2.5, 2}, {3, 3}, {2, 5}));  // just beside it
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {-1, 1}, {5, 1}, {-1, 2}));   // crossing edges, no vertex inside
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, a, b, c));                    // identical
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {1, 1}, {1, 1}, {1, 1}));     // a point inside
}

// Random, small-integer-grid (touching, shared, degenerate) and nearly-touching triangles against
// exact rationals (barycentrics; separating axes): zero disagreements.
TEST(GeometryTriangle2d, MatchExactRationals) {
  Rng rng(51);
  int disagree = 0, hits = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    glm::dvec2 t[6];
    for (auto& p : t) p = i % 3 == 0 ? rng.vec2(-1, 1) : rng.grid2(i % 3 == 1 ? 3 : 6);
    if (i % 5 == 0) t[3] = t[0] + rng.uniform(0, 1) * (t[1] - t[0]);  // a vertex on an edge, up to rounding
    glm::dvec2 p = i % 2 ? rng.vec2(-1, 7) : rng.grid2(6);
    disagree += point_in_triangle_2d(p, t[0], t[1], t[2]) != point_in_triangle_q(p, t[0], t[1], t[2]);
    bool ref = convex_overlap_q(t, 3, t + 3, 3);
    hits += ref;
    disagree += triangles_intersect_2d(t[0], t[1], t[2], t[3], t[4], t[5]) != ref;
  }
  EXPECT_GT(hits, kN / 10);
  EXPECT_EQ(disagree, 0);
}

}  // namespace
}  // namespace rastray::geometry
