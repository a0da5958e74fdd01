#include "common/geometry/plane.h"

#include <cmath>

#include "common/geometry/predicates.h"

namespace rastray::geometry {

Plane plane_from_points(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  glm::dvec3 n = glm::cross(b - a, c - a);
  return {n, glm::dot(n, a)};
}

int half_space_side(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p) {
  return -orient3d(a, b, c, p);  // orient3d > 0 below the plane, i.e. against the normal
}

std::optional<LinePlaneHit> line_plane(const glm::dvec3& o, const glm::dvec3& w, const Plane& plane,
                                       double parallel_cos) {
  double nw = glm::dot(plane.n, w);
  // Relative parallel test; the negated form also rejects NaN and a zero n or w.
  if (!(std::abs(nw) > parallel_cos * glm::length(plane.n) * glm::length(w))) return std::nullopt;
  double t = (plane.d - glm::dot(plane.n, o)) / nw;  // n.(o + t w) == d
  return LinePlaneHit{t, o + t * w};
}

std::optional<double> ray_plane(const Ray& ray, const Plane& plane, double t_min, double t_max) {
  auto hit = line_plane(ray.origin, ray.dir, plane);
  if (!hit || !(hit->t > t_min && hit->t < t_max)) return std::nullopt;
  return hit->t;
}

std::optional<PlanePlaneLine> plane_plane(const Plane& a, const Plane& b, double parallel_sin) {
  glm::dvec3 u = glm::cross(a.n, b.n);
  double uu = glm::dot(u, u);
  double scale = glm::dot(a.n, a.n) * glm::dot(b.n, b.n);
  if (!(uu > parallel_sin * parallel_sin * scale)) return std::nullopt;  // |u| = |n1||n2| sin
  glm::dvec3 p = glm::cross(a.d * b.n - b.d * a.n, u) / uu;  // on both planes, closest to the origin
  return PlanePlaneLine{p, u};
}

}  // namespace rastray::geometry
