// Ray against a torus, the higher-order surface of the catalogue: (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2)
// in the torus frame is a quartic in t. Robustly (docs/stiff_cases.md, case 23): first clip the ray to the
// bounding sphere of radius R + r, then restart the parameter at the entry point so the quartic's
// coefficients are well scaled, then isolate its real roots in the clipped interval and refine each by
// bisection-safeguarded Newton (polynomial.h). Tangent rays and thin tori (r << R) are not missed the
// way fixed-step marching or unguarded Newton miss them.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/ray.h"

namespace rastray::geometry {

struct Torus {
  glm::dvec3 center{0};
  glm::dvec3 axis{0, 0, 1};  // unit length
  double major = 1;  // R: centre to tube centre
  double minor = 0.25;  // r: tube radius, 0 < r (r > R gives a spindle torus)
};

// The implicit function in the torus frame: negative inside the tube, zero on the surface.
double torus_implicit(const Torus& torus, const glm::dvec3& p);
// The nearest t in (t_min, t_max) where the ray meets the torus.
std::optional<double> ray_torus(const Ray& ray, const Torus& torus, double t_min, double t_max);

}  // namespace rastray::geometry
