#include "common/geometry/ray_sphere_textbook.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace rastray::geometry {

SphereQuadratic ray_sphere_textbook(const Ray& ray, const glm::dvec3& center, double radius) {
  SphereQuadratic q;
  glm::dvec3 f = ray.origin - center;
  q.a = glm::dot(ray.dir, ray.dir);
  q.b = 2 * glm::dot(f, ray.dir);
  q.c = glm::dot(f, f) - radius * radius;
  q.disc = q.b * q.b - 4 * q.a * q.c;
  double root = q.disc >= 0 ? std::sqrt(q.disc) : std::numeric_limits<double>::quiet_NaN();
  q.t0 = (-q.b - root) / (2 * q.a);
  q.t1 = (-q.b + root) / (2 * q.a);  // cancels when -B and the root are close: the far sphere's near side
  return q;
}

int64_t ulps_apart(double a, double b) {
  // Map the doubles onto integers that are ordered like them (negatives mirrored below zero).
  auto ordered = [](double x) {
    int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<int64_t>::min() - i : i;
  };
  int64_t ia = ordered(a), ib = ordered(b);
  return ia > ib ? ia - ib : ib - ia;
}

}  // namespace rastray::geometry
