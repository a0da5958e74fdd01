// Ray-sphere: the stable quadratic with the Hearn-Baker discriminant against a 50-digit reference,
// next to the textbook formula (docs/stiff_cases.md, cases 17 and 18). Their cost per call is
// bench/ray_sphere_bench.cpp.
#include "common/geometry/ray_sphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::HP;
using test::Rng;

TEST(GeometryRaySphere, HandCases) {
  auto t = ray_sphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1, 0, 1e30);
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 4);
  auto roots = ray_sphere_roots(Ray{{0, 0, 5}, {0, 0, -2}}, {0, 0, 0}, 1);  // non-unit direction
  ASSERT_TRUE(roots);
  EXPECT_EQ(roots->x, 2);
  EXPECT_EQ(roots->y, 3);
  EXPECT_FALSE(ray_sphere(Ray{{0, 2, 5}, {0, 0, -1}}, {0, 0, 0}, 1, 0, 1e30));  // passes beside
  EXPECT_FALSE(ray_sphere(Ray{{0, 0, 5}, {0, 0, 1}}, {0, 0, 0}, 1, 0, 1e30));  // pointing away
  EXPECT_EQ(*ray_sphere(Ray{{0, 0, 0}, {0, 0, 1}}, {0, 0, 0}, 1, 0, 1e30), 1);  // from inside: the far root
  auto tangent = ray_sphere_roots(Ray{{0, 1, 5}, {0, 0, -1}}, {0, 0, 0}, 1);  // grazing: a double root
  ASSERT_TRUE(tangent);
  EXPECT_EQ(tangent->x, 5);
  EXPECT_EQ(tangent->y, 5);
  EXPECT_FALSE(ray_sphere_roots(Ray{{0, 0, 5}, {0, 0, 0}}, {0, 0, 0}, 1));  // no direction
  EXPECT_FALSE(ray_sphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1, 0, 3.5));  // beyond t_max
}

// Reference roots in 50 digits from the same double inputs (the cancellation in b^2 - ac costs at
// most ~log2(D^4) = 53 bits of the 166 at D = 1e4, leaving far more than a double's 53).
std::array<HP, 2> roots_hp(const Ray& ray, const glm::dvec3& c, double r) {
  HP fx = HP(ray.origin.x) - c.x, fy = HP(ray.origin.y) - c.y, fz = HP(ray.origin.z) - c.z;
  HP dx = ray.dir.x, dy = ray.dir.y, dz = ray.dir.z;
  HP a = dx * dx + dy * dy + dz * dz, b = fx * dx + fy * dy + fz * dz, cc = fx * fx + fy * fy + fz * fz - HP(r) * r;
  HP s = sqrt(b * b - a * cc);
  return {(-b - s) / a, (-b + s) / a};
}

// The textbook quadratic, for comparison.
double near_root_textbook(const Ray& ray, const glm::dvec3& c, double r) {
  glm::dvec3 f = ray.origin - c;
  double a = glm::dot(ray.dir, ray.dir), b = 2 * glm::dot(f, ray.dir), cc = glm::dot(f, f) - r * r;
  return (-b - std::sqrt(b * b - 4 * a * cc)) / (2 * a);
}

// Hearn-Baker in plain double, for comparison: f = o - c and the dot products round.
double near_root_plain_hearn_baker(const Ray& ray, const glm::dvec3& c, double r) {
  auto roots = ray_sphere_roots_fast(ray, c, r);
  return roots ? roots->x : std::numeric_limits<double>::quiet_NaN();
}

double percentile(double* v, int n, double p) {
  std::sort(v, v + n);
  return v[std::min(n - 1, int(p * n))];
}

// Rays from distance D (centre off the origin) aimed at random points of the unit ball: errors of
// both roots in ulps of the exact ones. Asserted: at most 1.6 ulps (the maximum reported for the
// Hearn-Baker discriminant with the stable root; docs/stiff_cases.md, case 17). Why it holds with room:
// f = o - c is kept exact, b, c and |f x d| are compensated dot products, and both quotients are
// corrected once, so each root is the correctly rounded value of a quantity known to ~2^-100 relative
// (measured max 1.06 ulps). Plain Hearn-Baker in double
// reaches ~9 ulps near the silhouette (printed), where l / sqrt(disc) multiplies f's rounding.
TEST(GeometryRaySphere, StableRootWithinOnePointSixUlps) {
  Rng rng(81);
  constexpr int kN = 4000;
  static double err_lib[kN], err_far[kN], err_plain[kN], err_text[kN];
  const double distances[4] = {10, 100, 1e3, 1e4};
  double worst = 0;
  for (double D : distances) {
    int n = 0;
    for (int i = 0; i < kN; ++i) {
      glm::dvec3 c = rng.vec3(-1, 1), target;
      do target = rng.vec3(-1, 1);
      while (glm::dot(target, target) > 1);
      Ray ray{c + D * rng.unit3(), c + target - (c + D * rng.unit3())};
      ray.dir = c + target - ray.origin;
      auto roots = ray_sphere_roots(ray, c, 1.0);
      auto ref = roots_hp(ray, c, 1.0);
      if (!roots) continue;  // the aimed point rounded outside a grazing ray: skip, not an error case
      err_lib[n] = test::ulps_error(roots->x, ref[0]);
      err_far[n] = test::ulps_error(roots->y, ref[1]);
      double plain = near_root_plain_hearn_baker(ray, c, 1.0);
      err_plain[n] = std::isnan(plain) ? 0.0 : test::ulps_error(plain, ref[0]);
      err_text[n] = test::ulps_error(near_root_textbook(ray, c, 1.0), ref[0]);
      worst = std::max({worst, err_lib[n], err_far[n]});
      ++n;
    }
    double max_lib = *std::max_element(err_lib, err_lib + n), max_far = *std::max_element(err_far, err_far + n);
    double max_plain = *std::max_element(err_plain, err_plain + n),
           max_text = *std::max_element(err_text, err_text + n);
    std::printf(
        "  D = %-6g near-root ulps: library median %.2f max %.2f (far root max %.2f) | plain Hearn-Baker "
        "median %.2f max %.2f | textbook median %.1f max %.0f\n",
        D, percentile(err_lib, n, 0.5), max_lib, max_far, percentile(err_plain, n, 0.5), max_plain,
        percentile(err_text, n, 0.5), max_text);
    EXPECT_GT(n, kN * 9 / 10);
    // Medians: the library's at most 1 ulp (measured 0.25); the textbook formula's above 30 from D = 100 on
    // (measured 82, 645, 7 685: its cancellation grows like D^2), so these rays do show the stiff case.
    EXPECT_LE(percentile(err_lib, n, 0.5), 1.0) << "D = " << D;
    if (D >= 100) {
      EXPECT_GT(percentile(err_text, n, 0.5), 30.0) << "D = " << D;
    }
  }
  EXPECT_LE(worst, 1.6);
}

// A ray starting on the sphere (origin = centre + r u, rounded): the root near t = 0 takes the sign of the
// side of the surface the rounded origin fell on, which is random. The compensated roots give that sign for
// every ray: asserted, 0 wrong (each root is the rounded value of a quantity known to ~2^-100 relative, and
// |f|^2 - r^2 is some 1e-16 r^2 off zero for a rounded origin). The plain formula gets it wrong in 17.4 % of
// these rays; asserted at least 5 %, so that the case stays stiff enough to show the difference. Right for
// the origin as rounded is not right for the surface it came from: secondary rays still need an offset
// origin (the renderers' business).
TEST(GeometryRaySphere, SurfaceOriginNearRootHasTheRoundedOriginsSign) {
  Rng rng(82);
  int wrong = 0, wrong_plain = 0, n = 0;
  for (int i = 0; i < 5000; ++i) {
    glm::dvec3 c = rng.vec3(-10, 10), u = rng.unit3();
    Ray ray{c + 3.0 * u, rng.unit3()};
    auto roots = ray_sphere_roots(ray, c, 3.0);
    if (!roots) continue;
    auto ref = roots_hp(ray, c, 3.0);
    const HP& small = abs(ref[0]) < abs(ref[1]) ? ref[0] : ref[1];
    double got = std::abs(roots->x) < std::abs(roots->y) ? roots->x : roots->y;
    ++n;
    wrong += (got > 0) != (small > 0);
    auto fast = ray_sphere_roots_fast(ray, c, 3.0);
    double got_plain = !fast ? 0.0 : std::abs(fast->x) < std::abs(fast->y) ? fast->x : fast->y;
    wrong_plain += (got_plain > 0) != (small > 0);
  }
  std::printf(
      "  origin on the surface: sign of the t~0 root wrong in %.1f%% (compensated), %.1f%% (plain) of %d rays\n",
      100.0 * wrong / n, 100.0 * wrong_plain / n, n);
  EXPECT_GT(n, 4500);  // nearly every ray has its t ~ 0 root (a few tangent ones round to no root)
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(wrong_plain, n / 20);
}

}  // namespace
}  // namespace rastray::geometry
