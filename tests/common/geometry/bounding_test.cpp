// Bounding boxes and spheres of point sets: containment exact, size within known bounds.
#include "common/geometry/bounding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

TEST(GeometryBounding, HandCases) {
  const std::array<glm::dvec3, 3> pts{{{0, 0, 0}, {2, 0, 0}, {1, 3, -1}}};
  Box3 b = bounding_box(pts);
  EXPECT_EQ(b.lo, glm::dvec3(0, 0, -1));
  EXPECT_EQ(b.hi, glm::dvec3(2, 3, 0));
  Box3 empty = bounding_box({});
  EXPECT_GT(empty.lo.x, empty.hi.x);
  EXPECT_LT(bounding_sphere({}).radius, 0);
  const std::array<glm::dvec3, 2> pair{{{-1, 0, 0}, {1, 0, 0}}};
  BoundingSphere s = bounding_sphere(pair);
  EXPECT_EQ(s.center, glm::dvec3(0));
  EXPECT_GE(s.radius, 1);
  EXPECT_LE(s.radius, 1 + 1e-14);  // rounded up by at most 16 eps
  const std::array<glm::dvec3, 1> one{{{5, 6, 7}}};
  EXPECT_EQ(bounding_sphere(one).radius, 0);
  EXPECT_TRUE(point_in_sphere({5, 6, 7}, bounding_sphere(one)));
}

// Random sets (clustered, flat, collinear, repeated, far from the origin): every point inside the
// sphere in exact arithmetic; radius between the lower bound diam / 2 and the box-centred sphere's.
TEST(GeometryBounding, SphereContainsEveryPointExactly) {
  Rng rng(141);
  int outside = 0, too_small = 0, too_big = 0;
  double worst_ratio = 0;
  for (int it = 0; it < 2000; ++it) {
    std::array<glm::dvec3, 64> pts;
    int n = rng.integer(1, 64);
    glm::dvec3 offset = rng.vec3(-1, 1) * std::pow(10.0, rng.integer(0, 8));
    double scale = std::pow(10.0, rng.integer(-6, 6));
    for (int i = 0; i < n; ++i) {
      glm::dvec3 p = rng.vec3(-1, 1);
      switch (it % 4) {
        case 1:
          p.z = 0;
          break;  // flat
        case 2:
          p = p.x * glm::dvec3(1, 2, 3);
          break;  // collinear
        case 3:
          if (i > 0 && rng.integer(0, 1)) p = (pts[i - 1] - offset) / scale;
          break;  // repeats
      }
      pts[i] = offset + scale * p;
    }
    std::span<const glm::dvec3> s(pts.data(), n);
    BoundingSphere sp = bounding_sphere(s);
    Q cx = Q(sp.center.x), cy = Q(sp.center.y), cz = Q(sp.center.z), rr = Q(sp.radius) * Q(sp.radius);
    double diam = 0;
    for (const auto& p : s) {
      Q dx = Q(p.x) - cx, dy = Q(p.y) - cy, dz = Q(p.z) - cz;
      outside += dx * dx + dy * dy + dz * dz > rr;
      for (const auto& q : s) diam = std::max(diam, glm::length(p - q));
    }
    Box3 b = bounding_box(s);
    double half_diag = 0.5 * glm::length(b.hi - b.lo);
    // No sphere can be smaller (1e-12: the diameter itself is a rounded double-precision length).
    too_small += sp.radius < 0.5 * diam * (1 - 1e-12);
    // The box-centred sphere bounds it, up to the rounding of its centre (an ulp of the offset per
    // axis, which matters when tiny sets sit far from the origin) and the 16 eps rounding up.
    double m = std::max({std::abs(sp.center.x), std::abs(sp.center.y), std::abs(sp.center.z)});
    double centre_ulp = std::nextafter(m, 2 * m + 1) - m;
    too_big += sp.radius > half_diag * (1 + 1e-12) + 2 * std::sqrt(3.0) * centre_ulp;
    if (diam > 1e6 * centre_ulp) worst_ratio = std::max(worst_ratio, sp.radius / (0.5 * diam));
  }
  std::printf(
      "  bounding sphere radius / (diameter / 2), worst: %.3f (the optimum is <= 1.225 by Jung's theorem; Ritter's "
      "pass is not optimal)\n",
      worst_ratio);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(too_small, 0);
  EXPECT_EQ(too_big, 0);
}

}  // namespace
}  // namespace rastray::geometry
