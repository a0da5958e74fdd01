#include "common/geometry/torus.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/polynomial.h"
#include "common/geometry/ray_sphere.h"

namespace rastray::geometry {

namespace {
// An orthonormal frame (e1, e2, axis) for the torus, e1 from the coordinate axis least parallel to it.
void frame(const glm::dvec3& axis, glm::dvec3& e1, glm::dvec3& e2) {
  glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  e1 = glm::normalize(glm::cross(axis, helper));
  e2 = glm::cross(axis, e1);
}

glm::dvec3 to_local(const glm::dvec3& v, const glm::dvec3& e1, const glm::dvec3& e2, const glm::dvec3& axis) {
  return {glm::dot(v, e1), glm::dot(v, e2), glm::dot(v, axis)};
}
}  // namespace

double torus_implicit(const Torus& torus, const glm::dvec3& p) {
  glm::dvec3 e1, e2;
  frame(torus.axis, e1, e2);
  glm::dvec3 q = to_local(p - torus.center, e1, e2, torus.axis);
  double R = torus.major, r = torus.minor;
  double g = glm::dot(q, q) + R * R - r * r;
  return g * g - 4 * R * R * (q.x * q.x + q.y * q.y);
}

std::optional<double> ray_torus(const Ray& ray, const Torus& torus, double t_min, double t_max) {
  double len = glm::length(ray.dir);
  if (!(len > 0)) return std::nullopt;
  glm::dvec3 e1, e2;
  frame(torus.axis, e1, e2);
  // The ray in the torus frame, unit direction: u = t * len.
  glm::dvec3 o = to_local(ray.origin - torus.center, e1, e2, torus.axis);
  glm::dvec3 d = to_local(ray.dir / len, e1, e2, torus.axis);
  double R = torus.major, r = torus.minor;
  // Bounding primitive: the sphere of radius R + r; its chord is the only place roots can be.
  auto chord = ray_sphere_roots(Ray{o, d}, glm::dvec3(0), R + r);
  if (!chord) return std::nullopt;
  double u_lo = std::max(chord->x, t_min * len), u_hi = std::min(chord->y, t_max * len);
  if (!(u_lo <= u_hi)) return std::nullopt;
  // Restart at the chord's start: p(s) = e + s d with |e| <= R + r keeps the coefficients small.
  double u0 = u_lo;
  glm::dvec3 e = o + u0 * d;
  double span = u_hi - u0;
  // (|p|^2 + R^2 - r^2)^2 - 4 R^2 (px^2 + py^2), with |p|^2 = s^2 + g1 s + g0 (|d| = 1) and
  // px^2 + py^2 = h2 s^2 + h1 s + h0.
  double g1 = 2 * glm::dot(e, d), g0 = glm::dot(e, e) + R * R - r * r;
  double h2 = d.x * d.x + d.y * d.y, h1 = 2 * (e.x * d.x + e.y * d.y), h0 = e.x * e.x + e.y * e.y;
  double k = 4 * R * R;
  double c[5] = {g0 * g0 - k * h0, 2 * g1 * g0 - k * h1, g1 * g1 + 2 * g0 - k * h2, 2 * g1, 1};
  double roots[4];
  int n = polynomial_roots(c, 4, 0.0, span, roots);
  for (int i = 0; i < n; ++i) {
    double t = (u0 + roots[i]) / len;
    if (t > t_min && t < t_max) return t;
  }
  return std::nullopt;
}

}  // namespace rastray::geometry
