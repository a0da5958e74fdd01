// How close to a shadow ray's origin a hit can be the tests' rounding rather than an occluder. A shadow ray
// starts off its surface by the point's error bound (shadow_ray); a hit nearer the origin than the bounds
// below may still be rounding -- another surface through the same point (the other half of a quad, a wall
// meeting the floor) whose computed t came out just above 0 -- and is not taken as an occluder. Each bound
// is a world-space distance set by the primitive's size and the origin's magnitude, never by the distance to
// the light: pbrt-v4's conservative t of the watertight test (Pharr, Jakob & Humphreys, "Physically Based
// Rendering", 4th ed., 6.8.4; the test is Woop, Benthin & Wald, JCGT 2013), and the root finders' tolerance
// for the curved shapes (docs/stiff_cases.md, cases 15 and 16).
#pragma once
#include <glm/glm.hpp>

#include "common/geometry/ray.h"
#include "common/geometry/ray_triangle.h"
#include "common/scene/scene.h"

namespace rastray {

// The triangle's t along `ray` is within this of its exact value wherever the exact t is near 0 (t units):
// the rounding of the watertight test's sheared vertices, edge values and scaled distance, plus the origin's
// own error (ray.origin_error) seen along the triangle's normal. `precision` is the test's arithmetic.
double triangle_near_bound(const geometry::Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                           Precision precision);

// The same for a sphere or analytic shape (t units): its root's rounding near the origin (or the root
// finder's tolerance for a torus), plus the origin's own error.
double curved_near_bound(const Scene& scene, uint32_t prim, const geometry::Ray& ray,
                         const geometry::RootFinding& finding);

}  // namespace rastray
