// Half-space side, line-plane and plane-plane (docs/stiff_cases.md, cases 9, 10 and 11).
#include "common/geometry/plane.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;
constexpr double kEps = 0x1p-53;

TEST(GeometryPlane, HandCases) {
  Plane p = plane_from_points({0, 0, 1}, {1, 0, 1}, {0, 1, 1});  // z = 1, normal +z
  EXPECT_EQ(p.n, glm::dvec3(0, 0, 1));
  EXPECT_EQ(p.d, 1);
  EXPECT_EQ(half_space_side({0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {5, 5, 3}), 1);
  EXPECT_EQ(half_space_side({0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {5, 5, -3}), -1);
  EXPECT_EQ(half_space_side({0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {0.1, 0.7, 1}), 0);
  auto h = line_plane({0, 0, 5}, {0, 0, -2}, p);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 2);
  EXPECT_EQ(h->point, glm::dvec3(0, 0, 1));
  EXPECT_FALSE(line_plane({0, 0, 5}, {1, 0, 0}, p));  // parallel
  EXPECT_FALSE(line_plane({0, 0, 1}, {1, 1, 0}, p));  // in the plane
  EXPECT_FALSE(line_plane({0, 0, 5}, {1, 0, 1e-13}, p));  // below the relative threshold
  EXPECT_TRUE(line_plane({0, 0, 5e-150}, {1e-150, 0, -1e-150}, Plane{{0, 0, 1e-150}, 0}));  // scale-free
  EXPECT_TRUE(ray_plane(Ray{{0, 0, 5}, {0, 0, -1}}, p, 0, 10));
  EXPECT_FALSE(ray_plane(Ray{{0, 0, 5}, {0, 0, 1}}, p, 0, 10));  // behind the origin
  auto line = plane_plane(Plane{{1, 0, 0}, 2}, Plane{{0, 1, 0}, 3});  // x = 2 and y = 3
  ASSERT_TRUE(line);
  EXPECT_EQ(line->point, glm::dvec3(2, 3, 0));
  EXPECT_EQ(line->dir, glm::dvec3(0, 0, 1));
  EXPECT_FALSE(plane_plane(Plane{{1, 0, 0}, 2}, Plane{{2, 0, 0}, 3}));  // parallel
  EXPECT_FALSE(plane_plane(Plane{{1, 0, 0}, 2}, Plane{{1, 1e-7, 0}, 3}));  // below 1e-6
}

// The half-space side is exact: random and nearly coplanar points against rationals.
TEST(GeometryPlane, HalfSpaceSideMatchesExact) {
  Rng rng(101);
  int disagree = 0;
  for (int i = 0; i < 10000; ++i) {
    glm::dvec3 a = rng.vec3(-5, 5), b = rng.vec3(-5, 5), c = rng.vec3(-5, 5);
    glm::dvec3 p = i % 2 ? rng.vec3(-5, 5) : a + rng.uniform(-1, 2) * (b - a) + rng.uniform(-1, 2) * (c - a);
    disagree += half_space_side(a, b, c, p) != -test::sign_of(test::orient3d_q(a, b, c, p));
  }
  EXPECT_EQ(disagree, 0);
}

// Lines at angle theta to random planes: t = (d - n.o) / n.w against the exact rational t.
// Bound: n.w has abs. error <= gamma(3) sum |n_i w_i|, d - n.o <= gamma(4) (|d| + sum |n_i o_i|),
// so |t - t*| <= (gamma(3) |t*| sum |n_i w_i| + gamma(4) (|d| + sum |n_i o_i|)) / |n.w|, first order;
// asserted with a factor 2 for the second-order terms and the final division.
TEST(GeometryPlane, LinePlaneErrorBoundedByConditioning) {
  Rng rng(102);
  int violations = 0, tested = 0;
  const double cosines[4] = {1, 1e-3, 1e-6, 1e-9};
  double worst[4] = {0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    int k = i % 4;
    Plane pl{rng.unit3() * rng.uniform(0.1, 10), rng.uniform(-10, 10)};
    glm::dvec3 nu = glm::normalize(pl.n), tangent = glm::normalize(glm::cross(nu, rng.unit3()));
    double c = cosines[k] * rng.uniform(0.5, 1);
    glm::dvec3 w = rng.uniform(0.1, 10) * (c * nu + std::sqrt(1 - c * c) * tangent);
    glm::dvec3 o = rng.vec3(-10, 10);
    auto h = line_plane(o, w, pl);
    if (!h) continue;
    ++tested;
    Q nw = Q(pl.n.x) * Q(w.x) + Q(pl.n.y) * Q(w.y) + Q(pl.n.z) * Q(w.z);
    Q no = Q(pl.n.x) * Q(o.x) + Q(pl.n.y) * Q(o.y) + Q(pl.n.z) * Q(o.z);
    double t = static_cast<double>((Q(pl.d) - no) / nw);
    glm::dvec3 an = glm::abs(pl.n);
    double sum_nw = glm::dot(an, glm::abs(w)), sum_no = glm::dot(an, glm::abs(o));
    double g3 = 3 * kEps / (1 - 3 * kEps), g4 = 4 * kEps / (1 - 4 * kEps);
    double bound = 2 * (g3 * std::abs(t) * sum_nw + g4 * (std::abs(pl.d) + sum_no)) / std::abs(static_cast<double>(nw));
    double err = std::abs(h->t - t);
    violations += err > bound;
    // Relative to the problem's scale (|t*| alone means nothing when d - n.o cancels to ~0).
    double scale = std::abs(t) + (std::abs(pl.d) + sum_no) / std::abs(static_cast<double>(nw));
    worst[k] = std::max(worst[k], err / scale);
  }
  std::printf("  line-plane worst error of t / its scale at cos = 1 / 1e-3 / 1e-6 / 1e-9: %.1e / %.1e / %.1e / %.1e\n",
              worst[0], worst[1], worst[2], worst[3]);
  EXPECT_GT(tested, 19000);
  EXPECT_EQ(violations, 0);
}

// Plane pairs at angle theta: the line's point against the exact rational point, and the error's
// growth as theta shrinks. Bound (first order): u = n1 x n2 is off by ~2 eps |n1||n2| per component,
// i.e. relative 2 eps / sin; the point inherits ~6 eps / sin relative to its size plus the
// cancellation in d1 n2 - d2 n1, ~2 eps (|d1||n2| + |d2||n1|) / |u|; asserted with a factor 4.
TEST(GeometryPlane, PlanePlaneErrorGrowsAsOneOverSine) {
  Rng rng(103);
  int violations = 0, tested = 0;
  const double sines[4] = {1, 1e-2, 1e-4, 4e-6};
  double worst_abs[4] = {0, 0, 0, 0};
  for (int i = 0; i < 8000; ++i) {
    int k = i % 4;
    glm::dvec3 n1 = rng.unit3(), t = glm::normalize(glm::cross(n1, rng.unit3()));
    double s = sines[k] * rng.uniform(0.5, 1);
    glm::dvec3 n2 = std::sqrt(1 - s * s) * n1 + s * t;
    Plane a{n1 * rng.uniform(0.5, 2), rng.uniform(-1, 1)}, b{n2 * rng.uniform(0.5, 2), rng.uniform(-1, 1)};
    auto line = plane_plane(a, b);
    if (!line) continue;
    ++tested;
    Q ux = Q(a.n.y) * Q(b.n.z) - Q(a.n.z) * Q(b.n.y), uy = Q(a.n.z) * Q(b.n.x) - Q(a.n.x) * Q(b.n.z),
      uz = Q(a.n.x) * Q(b.n.y) - Q(a.n.y) * Q(b.n.x);
    Q wx = Q(a.d) * Q(b.n.x) - Q(b.d) * Q(a.n.x), wy = Q(a.d) * Q(b.n.y) - Q(b.d) * Q(a.n.y),
      wz = Q(a.d) * Q(b.n.z) - Q(b.d) * Q(a.n.z);
    Q uu = ux * ux + uy * uy + uz * uz;
    glm::dvec3 p(static_cast<double>((wy * uz - wz * uy) / uu), static_cast<double>((wz * ux - wx * uz) / uu),
                 static_cast<double>((wx * uy - wy * ux) / uu));
    double nn = glm::length(a.n) * glm::length(b.n), sin_angle = std::sqrt(static_cast<double>(uu)) / nn;
    double spread = std::abs(a.d) * glm::length(b.n) + std::abs(b.d) * glm::length(a.n);
    double bound = 4 * (6 * kEps / sin_angle * glm::length(p) + 2 * kEps * spread / (sin_angle * nn));
    double err = glm::length(line->point - p);
    violations += err > bound;
    worst_abs[k] = std::max(worst_abs[k], err);
  }
  std::printf("  plane-plane worst point error (|d| <= 1) at sin = 1 / 1e-2 / 1e-4 / 4e-6: %.1e / %.1e / %.1e / %.1e\n",
              worst_abs[0], worst_abs[1], worst_abs[2], worst_abs[3]);
  EXPECT_GT(tested, 7000);
  EXPECT_EQ(violations, 0);
}

}  // namespace
}  // namespace rastray::geometry
