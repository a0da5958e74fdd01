#include "common/geometry/plane_frame.h"

#include <cmath>

namespace rastray::geometry {

PlaneFrame plane_frame(const glm::dvec3& origin, const glm::dvec3& normal) {
  PlaneFrame f;
  f.origin = origin;
  f.n = normal / glm::length(normal);
  glm::dvec3 a = glm::abs(f.n);
  glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                    : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                             : glm::dvec3(0, 0, 1);
  f.u = glm::normalize(axis - glm::dot(axis, f.n) * f.n);  // Gram-Schmidt: the axis minus its n part
  f.w = glm::cross(f.n, f.u);
  return f;
}

glm::dvec3 frame_point(const PlaneFrame& f, const glm::dvec3& p) { return frame_direction(f, p - f.origin); }

glm::dvec3 frame_direction(const PlaneFrame& f, const glm::dvec3& v) {
  return {glm::dot(v, f.u), glm::dot(v, f.w), glm::dot(v, f.n)};
}

FrameRay ray_in_plane_frame(const PlaneFrame& f, const glm::dvec3& s, const glm::dvec3& l) {
  FrameRay r;
  r.s = frame_point(f, s);
  r.l = frame_direction(f, l);
  r.t = -r.s.z / r.l.z;  // the n-coordinate s'_n + t l'_n reaches zero
  return r;
}

}  // namespace rastray::geometry
