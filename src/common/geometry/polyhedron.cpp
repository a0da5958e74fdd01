#include "common/geometry/polyhedron.h"

namespace rastray::geometry {

bool point_in_convex_polyhedron(const glm::dvec3& p, std::span<const Plane> planes) {
  for (const Plane& pl : planes)
    if (glm::dot(pl.n, p) > pl.d) return false;  // strictly outside this face
  return true;
}

std::optional<ConvexHit> ray_convex_polyhedron(const Ray& ray, std::span<const Plane> planes, double t_min,
                                               double t_max) {
  ConvexHit hit{t_min, t_max, -1, -1};
  for (size_t i = 0; i < planes.size(); ++i) {
    const Plane& pl = planes[i];
    double nw = glm::dot(pl.n, ray.dir);
    double gap = pl.d - glm::dot(pl.n, ray.origin);  // >= 0: origin inside this half-space
    if (nw == 0) {
      if (gap < 0) return std::nullopt;  // parallel and outside: never enters
      continue;
    }
    double t = gap / nw;  // where the ray crosses this face's plane
    if (nw < 0) {  // entering (moving against the outward normal)
      if (t > hit.t_enter) hit.t_enter = t, hit.face_enter = int(i);
    } else {  // leaving
      if (t < hit.t_exit) hit.t_exit = t, hit.face_exit = int(i);
    }
    if (hit.t_enter > hit.t_exit) return std::nullopt;
  }
  return hit;
}

}  // namespace rastray::geometry
