// The slab test of the BVH's scalar traversal and of its stepping walk, and the slack it needs so that it
// never rejects a box holding a primitive the chosen ray-triangle test would hit. Without that, the BVH
// loses hits the naive loop finds and `raytrace` is no longer `raytrace-naive` bit for bit.
#pragma once
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <utility>

#include "common/geometry/ray_exact.h"
#include "common/geometry/ray_triangle.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

// pbrt's gamma(3) for double: slab distances computed with three roundings are off by at most this much.
inline constexpr double kGamma3 =
    3 * std::numeric_limits<double>::epsilon() / (1 - 3 * std::numeric_limits<double>::epsilon());

// How much a box test must give for one ray-triangle test.
//  - watertight in double (the default): the test is exact on the double ray, so only the slab test's own
//    rounding needs slack (gamma3 on the far distance), as pbrt does;
//  - watertight in float: the test sees the ray and the vertices rounded to float (relative error 2^-24
//    each, a few roundings in the shear), i.e. an exact test on a triangle moved by well under
//    2^-20 (|p| + |o|); boxes grow by 2^-16 (|p| + |o|), a margin of 16 over that bound;
//  - Moller-Trumbore and planar: no such bound exists (a grazing ray can divide by a rounded determinant),
//    so the margin is generous: 2^-10 of the magnitudes in float, 2^-36 in double, checked on every stress
//    scene by the fast-equals-naive test (tests/raytrace/fast_equals_naive_test.cpp);
//  - in float, below 2^-126 the rounding is absolute: a few steps of 2^-149 each, whatever the magnitudes (a
//    soup of denormals moves by half its size). Float tests' boxes also grow by 2^-140 (512 such steps; beside
//    the relative growth of any box of normal floats, nothing).
struct BoxSlack {
  double grow_relative = 0;  // each box grows by this times (max |origin| + max |corner|) on every side
  double grow_absolute = 0;  // and by this much more
  // A box is entered when it starts before (closest t so far) * t_scale: the slab test's rounding, plus the
  // window in which closer() orders two hits exactly (a hit a little beyond the closest may still win).
  double t_scale = 1 + 2 * kGamma3 + 4 * geometry::kDepthTieRelative;
};

inline BoxSlack box_slack(const geometry::RayTriangleTest& test) {
  const bool f = test.precision == Precision::Float;
  if (test.method == RayTriangleMethod::Watertight && !f) return {};
  const double grow = test.method == RayTriangleMethod::Watertight ? std::ldexp(1.0, -16)
                      : f                                          ? std::ldexp(1.0, -10)
                                                                   : std::ldexp(1.0, -36);
  return {grow, f ? std::ldexp(1.0, -140) : 0.0, 1 + 4 * grow + 4 * geometry::kDepthTieRelative};
}

// Slab test: is the box entered within (t_min, t_max)? NaN-safe: an axis with a zero direction component
// and the origin on the slab gives NaN, which the comparisons ignore. `grow` widens the box on every side.
inline bool ray_box(const glm::dvec3& origin, const glm::dvec3& inv_dir, const Bounds& b, double t_min, double t_max,
                    double grow = 0) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (double(b.lo[a]) - grow - origin[a]) * inv_dir[a];
    double t1 = (double(b.hi[a]) + grow - origin[a]) * inv_dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t1 *= 1 + 2 * kGamma3;  // conservative: never lose a hit on the box boundary to rounding
    t_min = t0 > t_min ? t0 : t_min;
    t_max = t1 < t_max ? t1 : t_max;
    if (t_min > t_max) return false;
  }
  return true;
}

// The same slab test, answering where the box is entered: the entry distance (clamped to t_min), or +inf when
// the box is not entered within (t_min, t_max). Cells and nodes visited in order of entry use it.
inline double ray_box_entry(const glm::dvec3& origin, const glm::dvec3& inv_dir, const Bounds& b, double t_min,
                            double t_max, double grow = 0) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (double(b.lo[a]) - grow - origin[a]) * inv_dir[a];
    double t1 = (double(b.hi[a]) + grow - origin[a]) * inv_dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t1 *= 1 + 2 * kGamma3;
    t_min = t0 > t_min ? t0 : t_min;
    t_max = t1 < t_max ? t1 : t_max;
    if (t_min > t_max) return std::numeric_limits<double>::infinity();
  }
  return t_min;
}

// The absolute growth of box b for a ray from `origin` under `slack` (0 for the default test).
inline double box_growth(const BoxSlack& slack, const glm::dvec3& origin, const Bounds& b) {
  if (slack.grow_relative == 0) return 0;
  double o = std::max({std::abs(origin.x), std::abs(origin.y), std::abs(origin.z)});
  glm::vec3 m = glm::max(glm::abs(b.lo), glm::abs(b.hi));
  return slack.grow_relative * (o + double(std::max({m.x, m.y, m.z}))) + slack.grow_absolute;
}

}  // namespace rastray::raytrace
