// 2D point in triangle and triangle-triangle (docs/stiff_cases.md, case 7).
#include "common/geometry/triangle2d.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::convex_overlap_q;
using test::point_in_triangle_q;
using test::Q;
using test::Rng;

TEST(GeometryTriangle2d, PointHandCases) {
  glm::dvec2 a(0, 0), b(4, 0), c(0, 4);
  EXPECT_TRUE(point_in_triangle_2d({1, 1}, a, b, c));
  EXPECT_TRUE(point_in_triangle_2d({1, 1}, a, c, b));  // either winding
  EXPECT_TRUE(point_in_triangle_2d({2, 2}, a, b, c));  // on the hypotenuse
  EXPECT_TRUE(point_in_triangle_2d({0, 0}, a, b, c));  // on a vertex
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
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {1, 1}, {2, 1}, {1, 2}));  // one inside the other: no edge meets
  EXPECT_TRUE(triangles_intersect_2d({1, 1}, {2, 1}, {1, 2}, a, b, c));  // and the other way round
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {4, 0}, {0, 4}, {4, 4}));  // sharing an edge
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {4, 0}, {5, 0}, {5, 1}));  // sharing a vertex
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {2, 2}, {3, 3}, {2, 5}));  // a vertex on an edge
  EXPECT_FALSE(triangles_intersect_2d(a, b, c, {2.5, 2}, {3, 3}, {2, 5}));  // just beside it
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {-1, 1}, {5, 1}, {-1, 2}));  // crossing edges, no vertex inside
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, a, b, c));  // identical
  EXPECT_TRUE(triangles_intersect_2d(a, b, c, {1, 1}, {1, 1}, {1, 1}));  // a point inside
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

// The area of the intersection of two triangles, exactly: b clipped by each edge line of a (Sutherland
// and Hodgman) in rationals. Positive exactly when the interiors overlap.
Q overlap_area_q(const glm::dvec2* a, const glm::dvec2* b) {
  using P = std::pair<Q, Q>;
  auto cross = [](const P& o, const P& u, const P& v) -> Q {
    return (u.first - o.first) * (v.second - o.second) - (u.second - o.second) * (v.first - o.first);
  };
  std::vector<P> poly = {{Q(b[0].x), Q(b[0].y)}, {Q(b[1].x), Q(b[1].y)}, {Q(b[2].x), Q(b[2].y)}};
  std::vector<P> tri = {{Q(a[0].x), Q(a[0].y)}, {Q(a[1].x), Q(a[1].y)}, {Q(a[2].x), Q(a[2].y)}};
  int w = cross(tri[0], tri[1], tri[2]).sign();
  if (w == 0) return 0;
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const P &u = tri[e], &v = tri[(e + 1) % 3];
    std::vector<P> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const P &p = poly[i], &q = poly[(i + 1) % poly.size()];
      Q dp = cross(u, v, p) * w, dq = cross(u, v, q) * w;
      if (dp >= 0) out.push_back(p);
      if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) {
        Q t = dp / (dp - dq);
        out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
      }
    }
    poly = std::move(out);
  }
  Q area = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const P &p = poly[i], &q = poly[(i + 1) % poly.size()];
    area += p.first * q.second - p.second * q.first;
  }
  return area < 0 ? Q(-area) : area;
}

TEST(GeometryTriangle2d, InteriorsOverlapHandCases) {
  glm::dvec2 a(0, 0), b(4, 0), c(0, 4);
  EXPECT_FALSE(triangle_interiors_overlap_2d(a, b, c, {4, 0}, {0, 4}, {4, 4}));  // sharing an edge
  EXPECT_FALSE(triangle_interiors_overlap_2d(a, b, c, {4, 0}, {5, 0}, {5, 1}));  // sharing a vertex
  EXPECT_FALSE(triangle_interiors_overlap_2d(a, b, c, {2, 2}, {3, 3}, {2, 5}));  // a vertex on an edge
  EXPECT_FALSE(triangle_interiors_overlap_2d(a, b, c, {1, 0}, {3, 0}, {2, -1}));  // along a part of an edge
  EXPECT_TRUE(triangle_interiors_overlap_2d(a, b, c, {1, 0}, {3, 0}, {2, 1}));  // inside, on an edge
  EXPECT_TRUE(triangle_interiors_overlap_2d(a, b, c, {1, 1}, {2, 1}, {1, 2}));  // one inside the other
  EXPECT_TRUE(triangle_interiors_overlap_2d({1, 1}, {1, 2}, {2, 1}, a, b, c));  // other way round, clockwise
  EXPECT_TRUE(triangle_interiors_overlap_2d(a, b, c, {-1, 1}, {5, 1}, {-1, 2}));  // crossing, no vertex inside
  EXPECT_TRUE(triangle_interiors_overlap_2d(a, b, c, a, c, b));  // the same triangle
  EXPECT_FALSE(triangle_interiors_overlap_2d(a, b, c, {1, 1}, {2, 1}, {3, 1}));  // flat: no interior
}

// Random grid triangles (sharing edges, vertices and lines often) against the exact area of their
// intersection: zero disagreements, and both answers seen.
TEST(GeometryTriangle2d, InteriorsOverlapMatchExactArea) {
  Rng rng(52);
  int disagree = 0, hits = 0, touching = 0;
  constexpr int kN = 5000;
  for (int i = 0; i < kN; ++i) {
    glm::dvec2 t[6];
    for (auto& p : t) p = i % 4 == 0 ? rng.vec2(-1, 1) : rng.grid2(i % 4 == 1 ? 2 : 4);
    bool ref = overlap_area_q(t, t + 3) > 0;
    bool got = triangle_interiors_overlap_2d(t[0], t[1], t[2], t[3], t[4], t[5]);
    hits += ref;
    touching += !ref && convex_overlap_q(t, 3, t + 3, 3);
    disagree += got != ref;
    disagree += got != triangle_interiors_overlap_2d(t[3], t[4], t[5], t[0], t[1], t[2]);
  }
  EXPECT_GT(hits, kN / 10);
  EXPECT_GT(touching, kN / 20);  // closed triangles that meet with no common interior
  EXPECT_EQ(disagree, 0);
}

}  // namespace
}  // namespace rastray::geometry
