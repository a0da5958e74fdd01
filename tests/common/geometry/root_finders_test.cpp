// The torus's root finders (geometry/root_finding.h): the closed-form quartic and the Sturm sequence on
// polynomials with known roots, then every finder and bound on rays with known answers, and the failures each
// non-default finder is there to show (newton's far root, march's missed graze, closed-form's lost tangent).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/geometry/quartic.h"
#include "common/geometry/sturm.h"
#include "common/geometry/torus.h"

namespace rastray::geometry {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RootFinders, ClosedFormQuarticOnKnownRoots) {
  double roots[4];
  const double four[5] = {24, -50, 35, -10, 1};  // (x-1)(x-2)(x-3)(x-4)
  ASSERT_EQ(quartic_roots_closed_form(four, roots), 4);
  // 1e-9: Ferrari's depressing shift and resolvent cancel; on these small integers the measured error is ~1e-14,
  // the bound leaves room for other libm's cbrt/acos.
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], i + 1, 1e-9);
  const double biquadratic[5] = {4, 0, -5, 0, 1};  // (x^2 - 1)(x^2 - 4): q = 0, the z = y^2 branch
  ASSERT_EQ(quartic_roots_closed_form(biquadratic, roots), 4);
  const double expected[4] = {-2, -1, 1, 2};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], expected[i], 1e-12);
  const double none[5] = {1, 0, 2, 0, 1};  // (x^2 + 1)^2
  EXPECT_EQ(quartic_roots_closed_form(none, roots), 0);
  double cubic[3];
  ASSERT_EQ(cubic_roots_closed_form(-6, 11, -6, cubic), 3);  // (x-1)(x-2)(x-3), the trigonometric branch
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(cubic[i], i + 1, 1e-12);
  ASSERT_EQ(cubic_roots_closed_form(0, 0, -8, cubic), 1);  // x^3 = 8, Cardano's branch
  EXPECT_NEAR(cubic[0], 2, 1e-15);
}

TEST(RootFinders, SturmCountsAndRefines) {
  double roots[4];
  const double four[5] = {24, -50, 35, -10, 1};
  int steps = 0;
  ASSERT_EQ(sturm_roots(four, 4, 0, 10, 1e-14, roots, &steps), 4);
  // The refinement stops within 1e-14 of the bracket; Horner's rounding near x = 4 moves the computed root by
  // ~1.2e-13 at most (torus_test's bound): 2e-13.
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], i + 1, 2e-13);
  EXPECT_GT(steps, 0);
  EXPECT_EQ(sturm_roots(four, 4, 1.5, 3.5, 1e-14, roots), 2);  // only the two inside
  EXPECT_NEAR(roots[0], 2, 2e-13);
  const double tangent[3] = {1, -2, 1};  // (x - 1)^2: no sign change of p; the sequence still counts it
  ASSERT_EQ(sturm_roots(tangent, 2, -3, 3, 1e-14, roots), 1);
  EXPECT_NEAR(roots[0], 1, 1e-13);
  const double none[3] = {1, 0, 1};
  EXPECT_EQ(sturm_roots(none, 2, -3, 3, 1e-14, roots), 0);
  const double close[3] = {1 - 1e-10, -2, 1};  // two roots 2e-5 apart: bisection separates them
  ASSERT_EQ(sturm_roots(close, 2, -3, 3, 1e-14, roots), 2);
  EXPECT_NEAR(roots[1] - roots[0], 2 * std::sqrt(1 - (1 - 1e-10)), 1e-10);
}

RootFinding finder(RootFinder m, RootBound b = RootBound::Sphere) { return {m, b, 1e-12, 256}; }

// Straight through the tube's centre plane: the torus R = 1, r = 0.25 about z, entered at x = -1.25.
TEST(RootFinders, EveryFinderAndBoundOnAPlainRay) {
  const Torus t{{0, 0, 0}, {0, 0, 1}, 1.0, 0.25};
  const Ray ray{{-5, 0, 0}, {1, 0, 0}};
  for (RootFinder m : {RootFinder::Isolate, RootFinder::ClosedForm, RootFinder::Sturm, RootFinder::Newton})
    for (RootBound b : {RootBound::None, RootBound::Sphere, RootBound::Box}) {
      auto h = ray_torus(ray, t, 0, kInf, finder(m, b));
      ASSERT_TRUE(h) << int(m) << " " << int(b);
      // 1e-9: closed form loses the most here (cancellation in the resolvent); the others are within 1e-14.
      EXPECT_NEAR(*h, 3.75, m == RootFinder::ClosedForm ? 1e-9 : 1e-13) << int(m) << " " << int(b);
    }
  // Sphere tracing stops within its tolerance (1e-12 of the chord) before the surface.
  auto h = ray_torus(ray, t, 0, kInf, finder(RootFinder::March));
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, 3.75, 1e-11);
}

TEST(RootFinders, BoundsRejectRaysThatMissTheVolume) {
  const Torus t{{0, 0, 0}, {0, 0, 1}, 1.0, 0.25};
  const Ray above{{-5, 0, 0.5}, {1, 0, 0}};  // inside the bounding sphere (radius 1.25), above the box (|z| <= r)
  RootStats sphere, box;
  EXPECT_FALSE(ray_torus(above, t, 0, kInf, finder(RootFinder::Isolate, RootBound::Sphere), &sphere));
  EXPECT_FALSE(ray_torus(above, t, 0, kInf, finder(RootFinder::Isolate, RootBound::Box), &box));
  EXPECT_FALSE(sphere.bound_rejected);  // the sphere lets it through to the quartic
  EXPECT_TRUE(box.bound_rejected);  // the thinner box does not
}

// Along the axis direction at distance R - r + delta from it: for delta > 0 two roots at z = +-sqrt(r^2 -
// (r - delta)^2); for delta < 0 none; delta = 0 is the inner equator's tangent.
TEST(RootFinders, GrazingTheInnerEquator) {
  const Torus t{{0, 0, 0}, {0, 0, 1}, 1.0, 0.25};
  for (double delta : {1e-3, 1e-6}) {
    const Ray ray{{0.75 + delta, 0, -3}, {0, 0, 1}};
    // The ray's x is 0.75 + delta rounded; the exact root for that x.
    double d = (0.75 + delta) - 0.75;
    double z = std::sqrt(0.25 * 0.25 - (0.25 - d) * (0.25 - d));
    for (RootFinder m : {RootFinder::Isolate, RootFinder::Sturm}) {
      auto h = ray_torus(ray, t, 0, kInf, finder(m));
      ASSERT_TRUE(h) << int(m) << " delta " << delta;
      // Two roots 2z apart: each moves by eps / |p'| with |p'| ~ z, so a relative error of ~1e-16 / z^2 of t:
      // 1e-8 absolute at delta = 1e-6 (z ~ 7e-4).
      EXPECT_NEAR(*h, 3 - z, 1e-8) << int(m) << " delta " << delta;
    }
    auto ref = ray_torus_reference(ray, t, 0, kInf);
    ASSERT_TRUE(ref);
    EXPECT_NEAR(*ref, 3 - z, 1e-12);
  }
  const Ray outside{{0.75 - 1e-6, 0, -3}, {0, 0, 1}};
  EXPECT_FALSE(ray_torus(outside, t, 0, kInf, finder(RootFinder::Isolate)));
  EXPECT_FALSE(ray_torus(outside, t, 0, kInf, finder(RootFinder::Sturm)));
  // March: at the graze the distance shrinks only as fast as the ray closes on the tube, so 256 steps end short.
  const Ray graze{{0.75 + 1e-9, 0, -3}, {0, 0, 1}};
  EXPECT_TRUE(ray_torus(graze, t, 0, kInf, finder(RootFinder::Isolate)));
  EXPECT_FALSE(ray_torus(graze, t, 0, kInf, {RootFinder::March, RootBound::Sphere, 1e-12, 64}));
}

// Newton from the bounding sphere's entry, no bracket: on a ray that crosses the hole it can land on the far
// side's root. Somewhere among these rays it must; the default never does.
TEST(RootFinders, NewtonWithoutIsolationFindsAFarRoot) {
  const Torus t{{0, 0, 0}, {0, 0, 1}, 1.0, 1e-3};  // thin: the quartic's roots come in close pairs
  const glm::dvec3 eye(0, -2.5, 1.5);
  int wrong = 0, hits = 0;
  for (int k = 0; k < 360; ++k) {  // at the tube's centre circle, all around
    double u = 2 * M_PI * k / 360;
    const Ray ray{eye, glm::dvec3(std::cos(u), std::sin(u), 0) - eye};
    auto good = ray_torus(ray, t, 0, kInf, finder(RootFinder::Isolate));
    auto newton = ray_torus(ray, t, 0, kInf, finder(RootFinder::Newton));
    ASSERT_TRUE(good) << k;  // aimed at the tube's centre: the default always hits
    ++hits;
    if (newton && std::abs(*newton - *good) > 1e-6 * *good) ++wrong;
    if (newton) {
      EXPECT_GE(*newton, *good * (1 - 1e-9)) << "newton found a root before the first one";
    }
  }
  EXPECT_GT(wrong, 0) << hits;
}

}  // namespace
}  // namespace rastray::geometry
