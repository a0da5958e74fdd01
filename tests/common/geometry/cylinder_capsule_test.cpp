// Ray against a capped cylinder, segment closest points, capsule against capsule.
#include "common/geometry/cylinder_capsule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::HP;
using test::Rng;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(GeometryCylinder, HandCases) {
  Cylinder c{{0, 0, 0}, {0, 0, 2}, 1};
  auto h = ray_cylinder(Ray{{5, 0, 1}, {-1, 0, 0}}, c, 0, kInf);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 4);
  EXPECT_EQ(h->part, CylinderPart::Side);
  h = ray_cylinder(Ray{{0.5, 0, 5}, {0, 0, -1}}, c, 0, kInf);  // down the axis: the top cap
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 3);
  EXPECT_EQ(h->part, CylinderPart::Cap1);
  h = ray_cylinder(Ray{{0.5, 0, -5}, {0, 0, 1}}, c, 0, kInf);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->part, CylinderPart::Cap0);
  EXPECT_FALSE(ray_cylinder(Ray{{5, 0, 3}, {-1, 0, 0}}, c, 0, kInf));  // above the top
  EXPECT_FALSE(ray_cylinder(Ray{{5, 2, 1}, {-1, 0, 0}}, c, 0, kInf));  // beside
  EXPECT_FALSE(ray_cylinder(Ray{{2, 0, 5}, {0, 0, -1}}, c, 0, kInf));  // parallel, outside the radius
  h = ray_cylinder(Ray{{0, 0, 1}, {1, 0, 0}}, c, 0, kInf);  // from inside
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 1);
  h = ray_cylinder(Ray{{1, 0, 5}, {0, 0, -1}}, c, 0, kInf);  // down the side's surface: the cap rim
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 3);
  EXPECT_FALSE(ray_cylinder(Ray{{5, 0, 1}, {-1, 0, 0}}, Cylinder{{0, 0, 0}, {0, 0, 0}, 1}, 0, kInf));  // no axis
  h = ray_cylinder(Ray{{5, 0, 1}, {-1, 0, 0}}, Cylinder{{0, 0, 1}, {0, 0, 3}, 1}, 0, kInf);  // grazing the bottom rim
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 4);
}

// Reference: the same surface in 50 digits (axis, perpendicular parts, the quadratic in full).
double ray_cylinder_hp(const Ray& ray, const Cylinder& c) {
  HP ax[3], o[3], d[3];
  for (int k = 0; k < 3; ++k) ax[k] = HP(c.p1[k]) - c.p0[k], o[k] = HP(ray.origin[k]) - c.p0[k], d[k] = ray.dir[k];
  HP h = sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
  for (auto& v : ax) v /= h;
  HP os = o[0] * ax[0] + o[1] * ax[1] + o[2] * ax[2], ds = d[0] * ax[0] + d[1] * ax[1] + d[2] * ax[2];
  HP op[3], dp[3];
  for (int k = 0; k < 3; ++k) op[k] = o[k] - os * ax[k], dp[k] = d[k] - ds * ax[k];
  HP A = dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2], B = op[0] * dp[0] + op[1] * dp[1] + op[2] * dp[2];
  HP C = op[0] * op[0] + op[1] * op[1] + op[2] * op[2] - HP(c.radius) * c.radius;
  HP best = -1;
  HP disc = B * B - A * C;
  if (A > 0 && disc >= 0)
    for (int s : {-1, 1}) {
      HP t = (-B + s * sqrt(disc)) / A, z = os + t * ds;
      if (t > 0 && z >= 0 && z <= h && (best < 0 || t < best)) best = t;
    }
  if (ds != 0)
    for (int cap = 0; cap < 2; ++cap) {
      HP t = ((cap ? h : HP(0)) - os) / ds, w2 = 0;
      for (int k = 0; k < 3; ++k) w2 += (op[k] + t * dp[k]) * (op[k] + t * dp[k]);
      if (t > 0 && w2 <= HP(c.radius) * c.radius && (best < 0 || t < best)) best = t;
    }
  return static_cast<double>(best);
}

// Rays from outside aimed at random points of the side or a cap (not grazing: the aim makes at
// least ~6 degrees with the surface, and stays 1% away from the rims): the hit's t within 128 ulps
// of the reference. Why 128: this is plain double (no compensated sums as in ray_sphere); the unit
// axis and the perpendicular parts carry errors of a few eps |o - p0| (|o - p0| up to ~10x t), and
// near the silhouette the side's root amplifies them by up to 1/cos ~ 10 for these aims; measured
// median ~1 and worst ~50 ulps. A formula error (e.g. the textbook quadratic) costs thousands.
TEST(GeometryCylinder, AimedRaysWithinUlps) {
  Rng rng(151);
  int misses = 0, beyond = 0, n = 0;
  double worst = 0;
  static double errs[6000];
  for (int i = 0; i < 6000; ++i) {
    Cylinder c{rng.vec3(-2, 2), rng.vec3(-2, 2), rng.uniform(0.05, 1.5)};
    glm::dvec3 axis = c.p1 - c.p0;
    double h = glm::length(axis);
    if (h < 0.1) continue;
    glm::dvec3 a = axis / h, e1 = glm::normalize(glm::cross(a, rng.unit3())), e2 = glm::cross(a, e1);
    double phi = rng.uniform(0, 6.283185307179586);
    glm::dvec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2, target, normal;
    if (i % 3) {  // the side
      target = c.p0 + rng.uniform(0.01, 0.99) * axis + c.radius * radial;
      normal = radial;
    } else {  // a cap
      bool top = i % 2;
      target = (top ? c.p1 : c.p0) + rng.uniform(0, 0.99) * c.radius * radial;
      normal = top ? a : -a;
    }
    glm::dvec3 dir;
    do dir = rng.unit3();
    while (glm::dot(dir, normal) < 0.1);
    Ray ray{target + rng.uniform(1, 10) * dir, glm::dvec3(0)};
    ray.dir = target - ray.origin;
    double ref = ray_cylinder_hp(ray, c);
    auto hit = ray_cylinder(ray, c, 0, kInf);
    ++n;
    if (!hit || ref < 0) {
      ++misses;
      continue;
    }
    double e = test::ulps_error(hit->t, HP(ref));
    errs[n - 1] = e;
    worst = std::max(worst, e);
    beyond += e > 128;
  }
  std::sort(errs, errs + n);
  std::printf("  ray-cylinder: %d aimed rays, t error median %.1f, p99 %.1f, worst %.1f ulps\n", n, errs[n / 2],
              errs[n * 99 / 100], worst);
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(beyond, 0);
}

TEST(GeometryCapsule, HandCases) {
  auto c = closest_points_segments({0, 0, 0}, {2, 0, 0}, {1, 1, -1}, {1, 1, 1});  // crossing at a distance
  EXPECT_DOUBLE_EQ(c.s, 0.5);
  EXPECT_DOUBLE_EQ(c.t, 0.5);
  EXPECT_DOUBLE_EQ(c.dist2, 1);
  c = closest_points_segments({0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {5, 1, 0});  // parallel, end to end
  EXPECT_DOUBLE_EQ(c.dist2, 2);
  c = closest_points_segments({0, 0, 0}, {0, 0, 0}, {-1, 1, 0}, {1, 1, 0});  // a point and a segment
  EXPECT_DOUBLE_EQ(c.dist2, 1);
  c = closest_points_segments({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0});  // two points
  EXPECT_DOUBLE_EQ(c.dist2, 25);
  EXPECT_TRUE(capsules_intersect({{0, 0, 0}, {2, 0, 0}, 0.5}, {{1, 1, -1}, {1, 1, 1}, 0.5}));  // touching
  EXPECT_FALSE(capsules_intersect({{0, 0, 0}, {2, 0, 0}, 0.5}, {{1, 1, -1}, {1, 1, 1}, 0.49}));
  EXPECT_TRUE(capsules_intersect({{0, 0, 0}, {0, 0, 0}, 1}, {{0, 0, 0}, {0, 0, 0}, 0}));  // spheres
}

// Reference distance: min over the four end-to-segment distances and, when both parameters fall
// inside, the lines' critical point, all in 50 digits.
HP segment_distance_hp(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1) {
  auto pt_seg = [](const glm::dvec3& x, const glm::dvec3& a, const glm::dvec3& b) {
    HP d[3], w[3], dd = 0, wd = 0;
    for (int k = 0; k < 3; ++k) d[k] = HP(b[k]) - a[k], w[k] = HP(x[k]) - a[k], dd += d[k] * d[k], wd += w[k] * d[k];
    HP t = dd > 0 ? wd / dd : HP(0);
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    HP s = 0;
    for (int k = 0; k < 3; ++k) s += (w[k] - t * d[k]) * (w[k] - t * d[k]);
    return sqrt(s);
  };
  HP best = std::min({pt_seg(p0, q0, q1), pt_seg(p1, q0, q1), pt_seg(q0, p0, p1), pt_seg(q1, p0, p1)});
  HP u[3], v[3], r[3], a = 0, b = 0, c = 0, d = 0, e = 0;
  for (int k = 0; k < 3; ++k) {
    u[k] = HP(p1[k]) - p0[k], v[k] = HP(q1[k]) - q0[k], r[k] = HP(p0[k]) - q0[k];
    a += u[k] * u[k], b += u[k] * v[k], c += v[k] * v[k], d += u[k] * r[k], e += v[k] * r[k];
  }
  HP den = a * c - b * b;
  if (den > 0) {
    HP s = (b * e - c * d) / den, t = (a * e - b * d) / den;
    if (s > 0 && s < 1 && t > 0 && t < 1) {
      HP q = 0;
      for (int k = 0; k < 3; ++k) q += (r[k] + s * u[k] - t * v[k]) * (r[k] + s * u[k] - t * v[k]);
      best = std::min(best, sqrt(q));
    }
  }
  return best;
}

// Random, nearly parallel and degenerate segment pairs: distance within 1e-7 of the reference
// (segments of size ~1). Why that large: the distance is sqrt(|c0 - c1|^2), and an absolute error
// ~eps size^2 in the square becomes ~sqrt(eps) size = 1.5e-8 when the segments nearly meet (distance
// ~0); 1e-7 is ~7x that. Nearly parallel pairs are ill-conditioned in s and t (a e - b^2 ~ sin^2)
// but not in the distance, since Ericson re-solves s for the clamped t. Capsule decisions must then
// match the reference wherever |distance - (r1 + r2)| exceeds that 1e-7.
TEST(GeometryCapsule, ClosestPointsMatchReference) {
  Rng rng(152);
  int bad = 0, capsule_wrong = 0;
  double worst = 0;
  for (int i = 0; i < 6000; ++i) {
    glm::dvec3 p0 = rng.vec3(-1, 1), p1 = rng.vec3(-1, 1), q0 = rng.vec3(-1, 1), q1 = rng.vec3(-1, 1);
    if (i % 3 == 1) q1 = q0 + (p1 - p0) * rng.uniform(-2, 2) + 1e-9 * rng.vec3(-1, 1);  // nearly parallel
    if (i % 3 == 2) p1 = rng.integer(0, 1) ? p0 : p1, q1 = rng.integer(0, 1) ? q0 : q1;  // points
    auto c = closest_points_segments(p0, p1, q0, q1);
    HP ref = segment_distance_hp(p0, p1, q0, q1);
    double err = std::abs(std::sqrt(c.dist2) - static_cast<double>(ref));
    worst = std::max(worst, err);
    bad += err > 1e-7;
    double r1 = rng.uniform(0, 0.5), r2 = rng.uniform(0, 0.5);
    double gap = static_cast<double>(ref) - (r1 + r2);
    if (std::abs(gap) > 1e-7) capsule_wrong += capsules_intersect({p0, p1, r1}, {q0, q1, r2}) != (gap <= 0);
  }
  std::printf("  segment-segment distance: worst abs error %.1e (segments of size ~1)\n", worst);
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(capsule_wrong, 0);
}

}  // namespace
}  // namespace rastray::geometry
