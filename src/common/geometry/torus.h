// Ray against a torus, the higher-order surface of the catalogue: (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2)
// in the torus frame is a quartic in t. Robustly (docs/stiff_cases.md, case 23): take the ray into the torus's
// own frame scaled to unit size (by the power of two nearest 1 / (R + r): exact, unit_scale.h), so no finder
// sees the scene's unit; clip it to a bounding volume (the sphere of radius R + r, or the box R + r wide and r
// high); restart the parameter at the entry point so the quartic's coefficients are O(1); then find its real
// roots in the clipped interval by the chosen root finder (root_finding.h). The default isolates them by the
// derivative's roots and refines each by bisection-safeguarded Newton (polynomial.h): tangent rays and thin
// tori (r << R) are not missed the way fixed-step marching or unguarded Newton miss them.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/ray.h"
#include "common/geometry/root_finding.h"

namespace rastray::geometry {

struct Torus {
  glm::dvec3 center{0};
  glm::dvec3 axis{0, 0, 1};  // unit length
  double major = 1;  // R: centre to tube centre
  double minor = 0.25;  // r: tube radius, 0 < r (r > R gives a spindle torus)
  bool operator==(const Torus&) const = default;
};

// The implicit function in the torus frame: negative inside the tube, zero on the surface.
double torus_implicit(const Torus& torus, const glm::dvec3& p);
// The signed distance to the surface (what sphere tracing steps by): |(|q_xy| - R, q_z)| - r.
double torus_distance(const Torus& torus, const glm::dvec3& p);
// The point of the surface nearest p, and the outward unit normal there (p off the tube's centre circle).
glm::dvec3 torus_project(const Torus& torus, const glm::dvec3& p);
glm::dvec3 torus_normal(const Torus& torus, const glm::dvec3& p);
// The nearest t in (t_min, t_max) where the ray meets the torus, by `finding`; `stats` gains what it did.
std::optional<double> ray_torus(const Ray& ray, const Torus& torus, double t_min, double t_max,
                                const RootFinding& finding = {}, RootStats* stats = nullptr);
// The reference for accuracy: the default's root polished by Newton's method on the quartic evaluated at each
// point in double-double (106 bits, double_double.h), in the form that does not cancel near a thin tube: within
// an ulp of the exact root even on grazing rays (tests/stress/exact_oracle_test.cpp holds it to an exact oracle).
std::optional<double> ray_torus_reference(const Ray& ray, const Torus& torus, double t_min, double t_max);

}  // namespace rastray::geometry
