// The textbook ray-sphere quadratic, for comparison with ray_sphere.h's stable roots: with f = o - c,
// A t^2 + B t + C = 0 where A = d.d, B = 2 f.d, C = f.f - r^2; discriminant B^2 - 4AC, roots
// (-B -+ sqrt(disc)) / 2A. Far from the sphere B^2 and 4AC are huge and nearly equal (cancellation in the
// discriminant), and -B + sqrt(disc) cancels again for the near root: docs/stiff_cases.md, case 17.
#pragma once
#include <cstdint>

#include "common/geometry/ray.h"

namespace rastray::geometry {

struct SphereQuadratic {
  double a = 0, b = 0, c = 0;  // A, B, C as above
  double disc = 0;  // B^2 - 4AC
  double t0 = 0, t1 = 0;  // the roots (t0 <= t1 when A > 0); NaN when disc < 0
};
SphereQuadratic ray_sphere_textbook(const Ray& ray, const glm::dvec3& center, double radius);

// How many doubles lie between a and b (0 when equal; both finite). A symmetric ulp distance.
int64_t ulps_apart(double a, double b);

}  // namespace rastray::geometry
