// Circle-circle and sphere-sphere overlap, exact (docs/stiff_cases.md, case 5).
#include "common/geometry/circles.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

TEST(GeometryCircles, HandCases) {
  EXPECT_TRUE(circles_overlap({0, 0}, 1, {1.5, 0}, 1));
  EXPECT_TRUE(circles_overlap({0, 0}, 1, {2, 0}, 1));  // externally tangent
  EXPECT_FALSE(circles_overlap({0, 0}, 1, {std::nextafter(2.0, 3.0), 0}, 1));
  EXPECT_TRUE(circles_overlap({0, 0}, 3, {1, 0}, 1));  // one inside the other (discs overlap)
  EXPECT_TRUE(circles_overlap({0, 0}, 0, {0, 0}, 0));  // two equal points
  EXPECT_FALSE(circles_overlap({0, 0}, 0, {0, 1e-300}, 0));
  EXPECT_TRUE(spheres_overlap({0, 0, 0}, 1, {1, 2, 2}, 2));  // |c| = 3 = r1 + r2: tangent
  EXPECT_FALSE(spheres_overlap({0, 0, 0}, 1, {1, 2, 2}, std::nextafter(2.0, 0.0)));
}

// Huge: squared distances overflow (float near 1.8e19, double near 1.3e154); exact scaling does not.
TEST(GeometryCircles, HugeAndTangentStayCorrect) {
  EXPECT_TRUE(circles_overlap_naive({0, 0}, 1e19f, {3e19f, 0}, 1e19f));  // wrong: inf <= inf claims overlap
  EXPECT_FALSE(circles_overlap({0, 0}, 1e19, {3e19, 0}, 1e19));
  const double s = 0x1p520;  // 3-4-5 tangent at a scale where 25 s^2 overflows double
  EXPECT_TRUE(circles_overlap({0, 0}, 2 * s, {3 * s, 4 * s}, 3 * s));
  EXPECT_FALSE(circles_overlap({0, 0}, 2 * s, {3 * s, 4 * s}, std::nextafter(3 * s, 0.0)));
  const double t = 0x1p-560;  // and tiny, where the squares underflow
  EXPECT_TRUE(spheres_overlap({0, 0, 0}, 1 * t, {t, 2 * t, 2 * t}, 2 * t));
  EXPECT_FALSE(spheres_overlap({0, 0, 0}, 1 * t, {t, 2 * t, 2 * t}, std::nextafter(2 * t, 0.0)));
}

// Random and nearly tangent pairs (centre placed at r1 + r2 along a random direction, rounded)
// at random scales, against rationals: zero disagreements.
TEST(GeometryCircles, MatchExactRationals) {
  Rng rng(41);
  int disagree = 0, near_tangent_overlap = 0;
  for (int i = 0; i < 20000; ++i) {
    double scale = std::ldexp(1.0, rng.integer(-400, 400));
    glm::dvec3 c1 = rng.vec3(-1, 1) * scale, c2;
    double r1 = rng.uniform(0, 1) * scale, r2 = rng.uniform(0, 1) * scale;
    if (i % 2)
      c2 = rng.vec3(-1, 1) * scale;
    else
      c2 = c1 + (r1 + r2) * rng.unit3();
    Q dx = Q(c1.x) - Q(c2.x), dy = Q(c1.y) - Q(c2.y), dz = Q(c1.z) - Q(c2.z), rr = Q(r1) + Q(r2);
    bool ref3 = dx * dx + dy * dy + dz * dz <= rr * rr;
    bool ref2 = dx * dx + dy * dy <= rr * rr;
    if (i % 2 == 0) near_tangent_overlap += ref3;
    disagree += spheres_overlap(c1, r1, c2, r2) != ref3;
    disagree += circles_overlap(glm::dvec2(c1), r1, glm::dvec2(c2), r2) != ref2;
  }
  std::printf("  nearly tangent spheres: %d of 10000 truly overlap (the rest miss by rounding)\n",
              near_tangent_overlap);
  EXPECT_EQ(disagree, 0);
}

}  // namespace
}  // namespace rastray::geometry
