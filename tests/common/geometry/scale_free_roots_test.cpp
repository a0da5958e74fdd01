// The root finders do not depend on the scene's unit (issue 30): each works on the ray in the shape's own frame
// scaled to unit size by a power of two (unit_scale.h), so one view scaled by 2^k gives every finder the very
// same numbers, bit for bit, and scaled by 1e-6 or 1e6 (whose rounding differs) the same hits within the
// finder's own error. Before, the quartic's coefficients spanned 24 orders of magnitude at scale 1e6 and the
// Sturm sequence dropped its leading one (1 821 of 2 000 rays missed), and at 2^600 they overflowed.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/geometry/axis_frame.h"
#include "common/geometry/cylinder_capsule.h"
#include "common/geometry/torus.h"

namespace rastray::geometry {
namespace {

// torus.json's ring (tilted axis, r / R = 0.37) and rays from its camera's eye toward points within 1.2 r of
// the tube's centre circle: hits, misses and grazes.
const Torus kRing{{-0.55, 0.75, 0}, glm::normalize(glm::dvec3(0, 0.5, 0.866)), 0.75, 0.28};
const glm::dvec3 kEye(0, 2.4, 4.2);

std::vector<Ray> view_rays(int count) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), offset(-1.2, 1.2);
  const auto [e1, e2] = axis_frame(kRing.axis);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    double u = angle(rng), v = angle(rng), k = offset(rng);
    glm::dvec3 ring = std::cos(u) * e1 + std::sin(u) * e2;
    glm::dvec3 p =
        kRing.center + kRing.major * ring + k * kRing.minor * (std::cos(v) * ring + std::sin(v) * kRing.axis);
    rays.push_back({kEye, p - kEye});
  }
  return rays;
}

// The view scaled by s about the origin and moved by `offset`: origin and direction scaled alike, so t keeps
// its meaning.
Ray placed(const Ray& r, double s, const glm::dvec3& offset) { return {s * r.origin + offset, s * r.dir}; }
Torus placed(const Torus& t, double s, const glm::dvec3& offset) {
  return {s * t.center + offset, t.axis, s * t.major, s * t.minor};
}

struct Finder {
  const char* name;
  RootFinding finding;
  // The finder's own error on this view, relative to t: the stated tolerance between two scales is twice it
  // (each scale's root off the exact one by up to this), plus the exact root's own move with the rounding of
  // the scaled or moved inputs (the double-double reference's move: up to 1.6e-11 of t for the rays that
  // meet the tube obliquely 1e5 from the origin, whose coordinates are rounded to 1.5e-11 there).
  double error;
};
const Finder kFinders[] = {
    // isolate, sturm, newton: within 31 ulps (7e-15 at t ~ 5) of the reference on this view, any scale
    // (docs/analytic_surfaces.md); newton takes no far root here.
    {"isolate", {RootFinder::Isolate, RootBound::Sphere, 1e-12, 256}, 1e-14},
    {"isolate box", {RootFinder::Isolate, RootBound::Box, 1e-12, 256}, 1e-14},
    {"isolate no bound", {RootFinder::Isolate, RootBound::None, 1e-12, 256}, 2e-12},  // up to 6 000 ulps, 1.4e-12
    {"sturm", {RootFinder::Sturm, RootBound::Sphere, 1e-12, 256}, 1e-14},
    {"newton", {RootFinder::Newton, RootBound::Sphere, 1e-12, 256}, 1e-14},
    // closed form: its cancellation leaves up to 2.4e9 ulps (5e-7 relative) on this view
    {"closed-form", {RootFinder::ClosedForm, RootBound::Sphere, 1e-12, 256}, 1e-6},
    // march stops within its tolerance (1e-6 of the chord, ~2.5 / 5 of t) before the surface
    {"march 64", {RootFinder::March, RootBound::Sphere, 1e-6, 64}, 1e-6},
};

TEST(ScaleFreeRoots, PowerOfTwoScalesGiveEveryFinderTheSameBits) {
  const std::vector<Ray> rays = view_rays(300);
  for (const Finder& f : kFinders) {
    std::vector<std::optional<double>> unit;
    for (const Ray& r : rays) unit.push_back(ray_torus(r, kRing, 0, INFINITY, f.finding));
    for (int e : {-600, -20, 20, 600}) {
      const double s = std::ldexp(1.0, e);
      const Torus t = placed(kRing, s, glm::dvec3(0));
      int same = 0;
      for (size_t i = 0; i < rays.size(); ++i) {
        auto h = ray_torus(placed(rays[i], s, glm::dvec3(0)), t, 0, INFINITY, f.finding);
        same += h == unit[i];  // the same hit or miss, the same double
      }
      EXPECT_EQ(same, int(rays.size())) << f.name << " at 2^" << e;
    }
  }
}

TEST(ScaleFreeRoots, DecimalScalesAndAnOffsetGiveTheSameHitsWithinEachFindersError) {
  const std::vector<Ray> rays = view_rays(300);
  struct Place {
    const char* name;
    double s;
    glm::dvec3 offset;
  };
  const Place places[] = {{"1e-6", 1e-6, glm::dvec3(0)}, {"1e6", 1e6, glm::dvec3(0)}, {"1e5 away", 1, glm::dvec3(1e5)}};
  for (const Finder& f : kFinders) {
    int hits = 0;
    for (const Place& p : places) {
      const Torus t = placed(kRing, p.s, p.offset);
      for (size_t i = 0; i < rays.size(); ++i) {
        const Ray moved = placed(rays[i], p.s, p.offset);
        auto unit = ray_torus(rays[i], kRing, 0, INFINITY, f.finding);
        auto h = ray_torus(moved, t, 0, INFINITY, f.finding);
        ASSERT_EQ(h.has_value(), unit.has_value()) << f.name << " at " << p.name << ", ray " << i;
        if (!h) continue;
        ++hits;
        auto exact_unit = ray_torus_reference(rays[i], kRing, 0, INFINITY);
        auto exact_moved = ray_torus_reference(moved, t, 0, INFINITY);
        ASSERT_TRUE(exact_unit && exact_moved);
        const double tol = std::abs(*exact_moved - *exact_unit) + 2 * f.error * *unit;
        EXPECT_NEAR(*h, *unit, tol) << f.name << " at " << p.name << ", ray " << i;
      }
    }
    EXPECT_GT(hits, 300) << f.name;  // of 900: the view hits the tube with about half its rays
  }
}

// The cylinder's and capsule's quadratics were homogeneous already, but r^2 underflowed below r ~ 1e-154 and
// |o - p0|^2 overflowed above 1e154: in the frame scaled by 1 / r (cylinder_capsule.cpp) they are the same bits
// at any power-of-two scale.
TEST(ScaleFreeRoots, CylinderAndCapsuleGiveTheSameBitsAtPowerOfTwoScales) {
  const Cylinder cyl{{0.1, -0.4, 0.2}, {0.3, 0.9, -0.1}, 0.45, true};
  const Capsule cap{{0.1, -0.4, 0.2}, {0.3, 0.9, -0.1}, 0.45};
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> aim(-0.8, 0.8);
  std::vector<Ray> rays;
  for (int i = 0; i < 300; ++i) rays.push_back({kEye, glm::dvec3(aim(rng), aim(rng) + 0.25, aim(rng)) - kEye});
  for (int e : {-700, -20, 20, 700}) {
    const double s = std::ldexp(1.0, e);
    const Cylinder c{s * cyl.p0, s * cyl.p1, s * cyl.radius, true};
    const Capsule k{s * cap.p0, s * cap.p1, s * cap.radius};
    int same = 0, hits = 0;
    for (const Ray& r : rays) {
      auto a = ray_cylinder(r, cyl, 0, INFINITY), b = ray_cylinder(placed(r, s, glm::dvec3(0)), c, 0, INFINITY);
      same += a.has_value() == b.has_value() && (!a || (a->t == b->t && a->part == b->part));
      hits += a.has_value();
      same += ray_capsule(r, cap, 0, INFINITY) == ray_capsule(placed(r, s, glm::dvec3(0)), k, 0, INFINITY);
    }
    EXPECT_EQ(same, 2 * int(rays.size())) << "2^" << e;
    EXPECT_GT(hits, 50);
  }
}

}  // namespace
}  // namespace rastray::geometry
