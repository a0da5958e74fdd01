// Ray-sphere intersection with a numerically stable quadratic: the discriminant as
// r^2 - |f - (f.d)d|^2 (Hearn & Baker, "Computer Graphics with OpenGL"; f = origin - centre) and the
// root that avoids cancellation (q = -(b + sign(b) sqrt(disc)), t0 = c/q, t1 = q/a). shared/STRESS.md #17.
#pragma once
#include <optional>

#include "common/geometry/ray.h"

namespace rastray::geometry {

// Both parameters where the line o + t d meets the sphere (t0 <= t1), or nothing when it misses.
std::optional<glm::dvec2> ray_sphere_roots(const Ray& ray, const glm::dvec3& center, double radius);
// The nearest t in (t_min, t_max) where the ray meets the sphere.
std::optional<double> ray_sphere(const Ray& ray, const glm::dvec3& center, double radius, double t_min, double t_max);

}  // namespace rastray::geometry
