// Ray-sphere intersection with a numerically stable quadratic: the discriminant as r^2 - l^2, l the
// centre's distance from the line (Hearn & Baker, "Computer Graphics with OpenGL"; l = |f x d| / |d|,
// f = origin - centre), and the root that avoids cancellation (q = -(b + sign(b) sqrt(disc)),
// t0 = c/q, t1 = q/a); docs/stiff_cases.md, case 17. In plain double that still loses up to ~9 ulps near the
// silhouette (f = o - c and f x d round with error eps |f|, which l / sqrt(disc) amplifies), so the
// default version keeps f exact as a two-term sum, forms b, c and f x d as compensated dot products
// (Ogita, Rump & Oishi 2005) and corrects both quotients once: both roots within 1.6 ulps (measured
// max 1.1, tests/common/geometry/ray_sphere_test.cpp), at ~90 ns instead of ~6 ns.
#pragma once
#include <optional>

#include "common/geometry/ray.h"

namespace rastray::geometry {

// Both parameters where the line o + t d meets the sphere (t0 <= t1), or nothing when it misses.
std::optional<glm::dvec2> ray_sphere_roots(const Ray& ray, const glm::dvec3& center, double radius);
// The nearest t in (t_min, t_max) where the ray meets the sphere.
std::optional<double> ray_sphere(const Ray& ray, const glm::dvec3& center, double radius, double t_min, double t_max);
// The same roots by plain-double Hearn-Baker: ~15x faster, up to ~9 ulps off near the silhouette.
std::optional<glm::dvec2> ray_sphere_roots_fast(const Ray& ray, const glm::dvec3& center, double radius);

}  // namespace rastray::geometry
