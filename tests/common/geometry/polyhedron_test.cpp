// Convex polyhedra as half-spaces: point inside and ray clipping (Cyrus-Beck / Haines).
#include "common/geometry/polyhedron.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 0x1p-53;

const std::array<Plane, 6> kCube{
    {{{1, 0, 0}, 1}, {{-1, 0, 0}, 1}, {{0, 1, 0}, 1}, {{0, -1, 0}, 1}, {{0, 0, 1}, 1}, {{0, 0, -1}, 1}}};

TEST(GeometryPolyhedron, HandCases) {
  EXPECT_TRUE(point_in_convex_polyhedron({0, 0, 0}, kCube));
  EXPECT_TRUE(point_in_convex_polyhedron({1, 1, 1}, kCube));  // a corner
  EXPECT_FALSE(point_in_convex_polyhedron({1, 1, std::nextafter(1.0, 2.0)}, kCube));
  auto h = ray_convex_polyhedron(Ray{{0, 0, 5}, {0, 0, -1}}, kCube, 0, kInf);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t_enter, 4);
  EXPECT_EQ(h->t_exit, 6);
  EXPECT_EQ(h->face_enter, 4);  // z = 1
  EXPECT_EQ(h->face_exit, 5);
  EXPECT_FALSE(ray_convex_polyhedron(Ray{{0, 2, 5}, {0, 0, -1}}, kCube, 0, kInf));  // beside
  EXPECT_FALSE(ray_convex_polyhedron(Ray{{0, 0, 5}, {0, 0, 1}}, kCube, 0, kInf));  // away
  EXPECT_FALSE(ray_convex_polyhedron(Ray{{0, 2, 5}, {1, 0, 0}}, kCube, 0, kInf));  // parallel, outside
  auto inside = ray_convex_polyhedron(Ray{{0, 0, 0}, {1, 0, 0}}, kCube, 0, kInf);  // from inside
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->face_enter, -1);  // bounded by t_min
  EXPECT_EQ(inside->t_exit, 1);
  auto graze = ray_convex_polyhedron(Ray{{1, 1, 5}, {0, 0, -1}}, kCube, 0, kInf);  // along an edge
  ASSERT_TRUE(graze);
  // An octahedron |x| + |y| + |z| <= 1.
  std::array<Plane, 8> octa;
  for (int i = 0; i < 8; ++i) octa[i] = {{i & 1 ? -1.0 : 1.0, i & 2 ? -1.0 : 1.0, i & 4 ? -1.0 : 1.0}, 1};
  EXPECT_TRUE(point_in_convex_polyhedron({0.3, 0.3, 0.3}, octa));
  EXPECT_FALSE(point_in_convex_polyhedron({0.4, 0.4, 0.4}, octa));
  auto o = ray_convex_polyhedron(Ray{{-5, 0, 0}, {1, 0, 0}}, octa, 0, kInf);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->t_enter, 4);
  EXPECT_EQ(o->t_exit, 6);
}

// Random planes' polyhedra (tangent planes of a unit-ish sphere) and random rays against exact
// rationals. Each t = (d - n.o) / n.w has abs. error <= e_t = (gamma(3) |t| sum|n_i w_i| +
// gamma(4)(|d| + sum|n_i o_i|)) / |n.w| (first order; x2 margin): entering/exiting t are asserted
// within it, and a hit/miss decision may differ from the exact one only where the exact gap
// between t_enter and t_exit is within the two bounds.
TEST(GeometryPolyhedron, MatchExactRationalsWithinBounds) {
  Rng rng(131);
  const double g3 = 3 * kEps / (1 - 3 * kEps), g4 = 4 * kEps / (1 - 4 * kEps);
  int decision_wrong = 0, t_outside_bound = 0, ambiguous = 0, hits = 0, point_wrong = 0, n = 0;
  for (int i = 0; i < 4000; ++i, ++n) {
    std::array<Plane, 12> planes;
    int np = rng.integer(4, 12);
    for (int k = 0; k < np; ++k) {
      glm::dvec3 u = rng.unit3();
      planes[k] = {u * rng.uniform(0.5, 2), rng.uniform(0.5, 1.5)};
    }
    std::span<const Plane> poly(planes.data(), np);
    Ray ray{rng.unit3() * 4.0, rng.unit3() * 0.8 - rng.unit3() * 4.0};
    ray.dir = rng.vec3(-0.8, 0.8) - ray.origin;
    // Exact clipping in rationals, tracking each t's error bound for the double version.
    Q t0 = 0, t1;
    bool t1_inf = true, empty = false;
    double e0 = 0, e1 = 0;
    for (const Plane& pl : poly) {
      Q nw = Q(pl.n.x) * Q(ray.dir.x) + Q(pl.n.y) * Q(ray.dir.y) + Q(pl.n.z) * Q(ray.dir.z);
      Q gap = Q(pl.d) - (Q(pl.n.x) * Q(ray.origin.x) + Q(pl.n.y) * Q(ray.origin.y) + Q(pl.n.z) * Q(ray.origin.z));
      if (nw == 0) {
        empty |= gap < 0;
        continue;
      }
      Q t = gap / nw;
      double td = static_cast<double>(t);
      double bound = 2 *
                     (g3 * std::abs(td) * glm::dot(glm::abs(pl.n), glm::abs(ray.dir)) +
                      g4 * (std::abs(pl.d) + glm::dot(glm::abs(pl.n), glm::abs(ray.origin)))) /
                     std::abs(static_cast<double>(nw));
      if (nw < 0 && t > t0) t0 = t, e0 = bound;
      if (nw > 0 && (t1_inf || t < t1)) t1 = t, t1_inf = false, e1 = bound;
    }
    bool ref = !empty && (t1_inf || t0 <= t1);
    double gap = t1_inf ? kInf : static_cast<double>(t1 - t0);
    bool near_tie = std::abs(gap) <= e0 + e1;
    auto h = ray_convex_polyhedron(ray, poly, 0, kInf);
    hits += ref;
    ambiguous += near_tie && h.has_value() != ref;
    decision_wrong += !near_tie && h.has_value() != ref;
    if (h && ref) {
      t_outside_bound += std::abs(h->t_enter - static_cast<double>(t0)) > e0;
      if (!t1_inf) t_outside_bound += std::abs(h->t_exit - static_cast<double>(t1)) > e1;
    }
    // Point inside: n.p <= d has error <= gamma(3) (sum |n_i p_i|) + eps |d|; far from ties must match.
    glm::dvec3 p = rng.vec3(-1.5, 1.5);
    bool pref = true, ptie = false;
    for (const Plane& pl : poly) {
      Q v = Q(pl.n.x) * Q(p.x) + Q(pl.n.y) * Q(p.y) + Q(pl.n.z) * Q(p.z) - Q(pl.d);
      pref &= v <= 0;
      ptie |=
          std::abs(static_cast<double>(v)) <= 2 * (g3 * glm::dot(glm::abs(pl.n), glm::abs(p)) + kEps * std::abs(pl.d));
    }
    point_wrong += !ptie && point_in_convex_polyhedron(p, poly) != pref;
  }
  std::printf(
      "  ray vs convex polyhedron: %d of %d rays hit; decisions differing from exact: %d far from ties, "
      "%d within rounding of a tie\n",
      hits, n, decision_wrong, ambiguous);
  EXPECT_GT(hits, n / 5);
  EXPECT_EQ(decision_wrong, 0);
  EXPECT_EQ(t_outside_bound, 0);
  EXPECT_EQ(point_wrong, 0);
}

}  // namespace
}  // namespace rastray::geometry
