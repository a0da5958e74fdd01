// Ray-torus by root isolation in the bounding sphere, and the polynomial root finder under it
// (docs/stiff_cases.md, case 23: tangent and thin tori).
#include "common/geometry/torus.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"
#include "common/geometry/polynomial.h"

namespace rastray::geometry {
namespace {
using test::HP;
using test::Rng;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(GeometryPolynomial, RootsHandCases) {
  double roots[4];
  const double quad[3] = {-2, 0, 1};  // x^2 - 2
  ASSERT_EQ(polynomial_roots(quad, 2, -5, 5, roots), 2);
  EXPECT_DOUBLE_EQ(roots[0], -std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(roots[1], std::sqrt(2.0));
  const double quartic[5] = {24, -50, 35, -10, 1};  // (x-1)(x-2)(x-3)(x-4)
  ASSERT_EQ(polynomial_roots(quartic, 4, 0, 10, roots), 4);
  // 1e-12: Horner's error bound at x = 4 is 4 eps sum |c_i| 4^i ~ 7.5e-13, over |p'(4)| = 6 a root
  // error of ~1.2e-13 at most; the others are smaller.
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], i + 1, 1e-12);
  EXPECT_EQ(polynomial_roots(quartic, 4, 1.5, 2.5, roots), 1);  // only the root inside the interval
  const double tangent[3] = {1, -2, 1};  // (x - 1)^2: a double root, no sign change
  ASSERT_EQ(polynomial_roots(tangent, 2, -3, 3, roots), 1);
  EXPECT_EQ(roots[0], 1);
  const double none[3] = {1, 0, 1};  // x^2 + 1
  EXPECT_EQ(polynomial_roots(none, 2, -3, 3, roots), 0);
  const double close[3] = {1 - 1e-12, -2, 1};  // (x - 1)^2 - delta, delta ~ 1e-12: two roots ~2e-6 apart
  ASSERT_EQ(polynomial_roots(close, 2, -3, 3, roots), 2);
  // Expected 2 sqrt(delta) for the delta actually stored (1 - close[0] is exact). Tolerance: near
  // x = 1 Horner's error is ~4 eps and |p'| = 2 sqrt(delta), so each root is good to ~5e-10.
  EXPECT_NEAR(roots[1] - roots[0], 2 * std::sqrt(1 - close[0]), 1e-9);
}

// The naive alternative, for comparison: sample the quartic at 32 even steps along the bounding
// sphere's chord and bisect the first sign change. Misses every tube thinner than a step and every
// tangent touch.
bool ray_torus_marching(const Ray& ray, const Torus& tor) {
  glm::dvec3 helper = std::abs(tor.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 e1 = glm::normalize(glm::cross(tor.axis, helper)), e2 = glm::cross(tor.axis, e1);
  double L = glm::length(ray.dir), R = tor.major, r = tor.minor;
  glm::dvec3 o = ray.origin - tor.center, d = ray.dir / L;
  o = {glm::dot(o, e1), glm::dot(o, e2), glm::dot(o, tor.axis)};
  d = {glm::dot(d, e1), glm::dot(d, e2), glm::dot(d, tor.axis)};
  double b = glm::dot(o, d), c = glm::dot(o, o) - (R + r) * (R + r), disc = b * b - c;
  if (disc < 0) return false;
  double lo = -b - std::sqrt(disc), hi = -b + std::sqrt(disc);
  auto f = [&](double s) {
    glm::dvec3 p = o + s * d;
    double g = glm::dot(p, p) + R * R - r * r;
    return g * g - 4 * R * R * (p.x * p.x + p.y * p.y);
  };
  for (int k = 1; k <= 32; ++k)
    if (f(lo + (hi - lo) * k / 32) < 0) return true;  // inside the tube at a sample
  return false;
}

TEST(GeometryTorus, HandCases) {
  Torus t{{0, 0, 0}, {0, 0, 1}, 1, 0.25};
  auto h = ray_torus(Ray{{-5, 0, 0}, {1, 0, 0}}, t, 0, kInf);  // through the centre, in the plane
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, 5 - 1.25, 1e-12);  // a simple root of a well-scaled quartic: ~1e-15, 1e-12 generous
  h = ray_torus(Ray{{-5, 0, 0}, {1, 0, 0}}, t, 3.8, kInf);  // skipping the first wall
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, 5 - 0.75, 1e-12);
  EXPECT_FALSE(ray_torus(Ray{{0, 0, 5}, {0, 0, -1}}, t, 0, kInf));  // down the hole
  EXPECT_FALSE(ray_torus(Ray{{-5, 0, 0.3}, {1, 0, 0}}, t, 0, kInf));  // above the tube
  EXPECT_FALSE(ray_torus(Ray{{-5, 5, 0}, {1, 0, 0}}, t, 0, kInf));  // outside the bounding sphere
  // Tangent: the line z = r touches the top of the tube at x = -R and x = +R (double roots). A
  // sign-change search misses it; isolation finds the extremum that touches zero.
  h = ray_torus(Ray{{-5, 0, 0.25}, {1, 0, 0}}, t, 0, kInf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, 4, 1e-6);  // a double root is only determined to ~sqrt(eps)
  EXPECT_FALSE(ray_torus_marching(Ray{{-5, 0, 0.25}, {1, 0, 0}}, t));  // marching misses the touch
  EXPECT_FALSE(ray_torus(Ray{{-5, 0, 0.25 * (1 + 1e-6)}, {1, 0, 0}}, t, 0, kInf));  // just above: miss
  EXPECT_TRUE(ray_torus(Ray{{-5, 0, 0.25 * (1 - 1e-6)}, {1, 0, 0}}, t, 0, kInf));  // just below: hit
  // A tilted, moved torus and a non-unit direction.
  Torus m{{10, -3, 2}, glm::normalize(glm::dvec3(1, 1, 0)), 2, 0.5};
  // Straight down at the centre: the axis is horizontal, so the ray crosses the ring's tube.
  h = ray_torus(Ray{{10, -3, 12}, {0, 0, -4}}, m, 0, kInf);
  ASSERT_TRUE(h);
  // On the surface: |grad f| ~ 8 R^2 r = 16 here, so 1e-9 means within ~1e-10 of the surface.
  EXPECT_NEAR(torus_implicit(m, glm::dvec3(10, -3, 12) + *h * glm::dvec3(0, 0, -4)), 0, 1e-9);
}

// The implicit function in 50 digits along the ray, and Newton on it from a double root estimate.
HP implicit_hp(const Ray& ray, const Torus& tor, const HP& t) {
  // Torus frame exactly as the library builds it (the frame's rounding is part of the inputs).
  glm::dvec3 helper = std::abs(tor.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 e1 = glm::normalize(glm::cross(tor.axis, helper)), e2 = glm::cross(tor.axis, e1);
  HP p[3];
  for (int k = 0; k < 3; ++k) p[k] = HP(ray.origin[k]) + t * ray.dir[k] - tor.center[k];
  auto dot = [&](const glm::dvec3& v) { return p[0] * v.x + p[1] * v.y + p[2] * v.z; };
  HP x = dot(e1), y = dot(e2), z = dot(tor.axis);
  HP R = tor.major, r = tor.minor, g = x * x + y * y + z * z + R * R - r * r;
  return g * g - 4 * R * R * (x * x + y * y);
}
HP polish_hp(const Ray& ray, const Torus& tor, double t0) {
  HP t = t0;
  for (int it = 0; it < 30; ++it) {
    HP h = HP(1e-30) * (1 + abs(t));  // central difference step: ~sqrt of the 50-digit precision
    HP f = implicit_hp(ray, tor, t), df = (implicit_hp(ray, tor, t + h) - implicit_hp(ray, tor, t - h)) / (2 * h);
    if (df == 0) break;
    HP step = f / df;
    t -= step;
    if (abs(step) < HP(1e-40) * (1 + abs(t))) break;
  }
  return t;
}

// Rays from outside aimed at random surface points of fat and thin tori (r/R from 0.5 down to
// 1e-3), not grazing: never a miss, never a hit beyond the aimed point, and the returned t within
// 1e-9 relative of a true root (the polished 50-digit root next to it). Why 1e-9: the quartic's
// coefficients come from the ray in the torus frame with relative errors ~eps, and a simple root
// of a quartic whose terms cancel to f = 0 amplifies that by |sum of terms| / (|f'| t), large for
// thin tori (r/R = 1e-3) seen from afar; measured worst ~3e-12, so 1e-9 leaves a wide margin.
TEST(GeometryTorus, AimedRaysHitAccurately) {
  Rng rng(161);
  int misses = 0, beyond_target = 0, inaccurate = 0, n = 0, marching_misses[4] = {0, 0, 0, 0};
  double worst = 0;
  const double ratios[4] = {0.5, 0.1, 0.01, 0.001};
  for (int i = 0; i < 4000; ++i, ++n) {
    Torus tor{rng.vec3(-3, 3), rng.unit3(), rng.uniform(0.5, 2), 0};
    tor.minor = tor.major * ratios[i % 4];
    glm::dvec3 helper = std::abs(tor.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 e1 = glm::normalize(glm::cross(tor.axis, helper)), e2 = glm::cross(tor.axis, e1);
    double u = rng.uniform(0, 6.283185307179586), v = rng.uniform(0, 6.283185307179586);
    glm::dvec3 ring = std::cos(u) * e1 + std::sin(u) * e2;
    glm::dvec3 normal = std::cos(v) * ring + std::sin(v) * tor.axis;
    glm::dvec3 target = tor.center + tor.major * ring + tor.minor * normal;
    glm::dvec3 dir;
    do dir = rng.unit3();
    while (glm::dot(dir, normal) < 0.2);
    Ray ray{target + rng.uniform(2, 6) * (tor.major + tor.minor) * dir, glm::dvec3(0)};
    ray.dir = (target - ray.origin) * rng.uniform(0.3, 3);
    double t_aim = glm::length(target - ray.origin) / glm::length(ray.dir);
    marching_misses[i % 4] += !ray_torus_marching(ray, tor);
    auto h = ray_torus(ray, tor, 0, kInf);
    if (!h) {
      ++misses;
      continue;
    }
    beyond_target += *h > t_aim * (1 + 1e-9);  // 1e-9: the t accuracy asserted below
    HP root = polish_hp(ray, tor, *h);
    double rel = static_cast<double>(abs(HP(*h) - root) / root);
    worst = std::max(worst, rel);
    inaccurate += rel > 1e-9;
  }
  std::printf(
      "  ray-torus: %d aimed rays (r/R 0.5 .. 0.001), worst relative t error %.1e; 32-step marching misses "
      "%.0f%% / %.0f%% / %.0f%% / %.0f%% at r/R = 0.5 / 0.1 / 0.01 / 0.001\n",
      n, worst, 400.0 * marching_misses[0] / n, 400.0 * marching_misses[1] / n, 400.0 * marching_misses[2] / n,
      400.0 * marching_misses[3] / n);
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(beyond_target, 0);
  EXPECT_EQ(inaccurate, 0);
}

}  // namespace
}  // namespace rastray::geometry
