// The textbook forms (textbook.h) fail where their robust counterparts do not: each case below is one of the
// intersection lab's stiff presets.
#include "common/geometry/textbook.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/geometry/circles.h"
#include "common/geometry/cylinder_capsule.h"
#include "common/geometry/polynomial.h"
#include "common/geometry/torus.h"
#include "common/geometry/torus_quartic.h"

namespace rastray::geometry {
namespace {

TEST(GeometryTextbook, MidRadiusRoundsTouchingFloatIntervalsApart) {
  Interval<float> a{-0.999000013f, -0.888000011f}, b{-0.888000011f, 0.0419999957f};  // touching at -0.888
  EXPECT_TRUE(intervals_overlap(a, b));
  EXPECT_FALSE(intervals_overlap_mid_radius_naive(to_mid_radius_textbook(a), to_mid_radius_textbook(b)));
  EXPECT_TRUE(intervals_overlap_mid_radius(to_mid_radius(a), to_mid_radius(b)));
  EXPECT_TRUE(intervals_overlap_mid_radius_naive(to_mid_radius_textbook(Interval<float>{0, 2}),
                                                 to_mid_radius_textbook(Interval<float>{2, 3})));  // dyadic: exact
}

TEST(GeometryTextbook, FloatSquaresOverflowIntoOverlap) {
  const double s = 1e20;  // 3-4-5 apart by 5e20, radii summing to 4.9e20: apart
  EXPECT_FALSE(spheres_overlap({0, 0, 0}, 2.4 * s, {3 * s, 4 * s, 0}, 2.5 * s));
  EXPECT_TRUE(spheres_overlap_textbook({0, 0, 0}, float(2.4 * s), {float(3 * s), float(4 * s), 0}, float(2.5 * s)));
  EXPECT_FALSE(spheres_overlap_textbook({0, 0, 0}, 2.4f, {3, 4, 0}, 2.5f));  // at unit scale it is right
}

TEST(GeometryTextbook, ParallelSegmentsGiveNaN) {
  glm::dvec3 p0(-4, 0, 0), p1(2, 0, 0), q0(-1, 1.5, 0), q1(4, 1.5, 0);
  EXPECT_TRUE(std::isnan(segment_distance_textbook(p0, p1, q0, q1)));
  EXPECT_EQ(closest_points_segments(p0, p1, q0, q1).dist2, 1.5 * 1.5);
  EXPECT_NEAR(segment_distance_textbook({0, 0, 0}, {2, 0, 0}, {1, -1, 1}, {1, 1, 1}), 1, 1e-15);  // crossing
}

TEST(GeometryTextbook, MarchStepsOverAThinTube) {
  Torus thin{{0, 0, 0}, {0, 0, 1}, 2, 0.02};
  Ray ray{{-10.3, 2, 0.015}, {1, 0, 0}};  // inside the tube for t in about [10.07, 10.53]
  double c[5];
  torus_quartic(ray, thin, c);
  EXPECT_EQ(march_sign_change(c, 4, 0, 20, 32), -1);  // samples at 10.0 and 10.625: both outside
  EXPECT_GE(march_sign_change(c, 4, 0, 20, 64), 0);  // half the step finds it
  double roots[4];
  EXPECT_EQ(polynomial_roots(c, 4, 0, 20, roots), 2);
}

}  // namespace
}  // namespace rastray::geometry
