#include "common/geometry/ray_sphere.h"

#include <cmath>
#include <utility>

namespace rastray::geometry {

std::optional<glm::dvec2> ray_sphere_roots(const Ray& ray, const glm::dvec3& center, double radius) {
  glm::dvec3 f = ray.origin - center;
  double a = glm::dot(ray.dir, ray.dir);
  if (a == 0) return std::nullopt;
  double b = glm::dot(f, ray.dir);                 // half the linear coefficient
  double c = glm::dot(f, f) - radius * radius;
  glm::dvec3 perp = f - (b / a) * ray.dir;         // f minus its projection on d: the closest approach
  double disc = radius * radius - glm::dot(perp, perp);  // Hearn-Baker: (b^2 - ac)/a without cancellation
  if (disc < 0) return std::nullopt;
  double q = -(b + std::copysign(std::sqrt(a * disc), b));  // stable: b and the root add, never cancel
  double t0 = q != 0 ? c / q : 0.0, t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);
  return glm::dvec2(t0, t1);
}

std::optional<double> ray_sphere(const Ray& ray, const glm::dvec3& center, double radius, double t_min, double t_max) {
  auto roots = ray_sphere_roots(ray, center, radius);
  if (!roots) return std::nullopt;
  if (roots->x > t_min && roots->x < t_max) return roots->x;
  if (roots->y > t_min && roots->y < t_max) return roots->y;
  return std::nullopt;
}

}  // namespace rastray::geometry
