#include "common/geometry/bounding.h"

#include <cmath>
#include <limits>

namespace rastray::geometry {

namespace {
constexpr double kEps = 0x1p-53;

// The largest distance from c to a point, rounded up so it bounds the exact distances: the squared
// distance has relative error <= 5 eps (3 differences, 3 products, 2 sums, first order), the square
// root adds 1 eps and the final product 1 eps; (1 + 16 eps) covers them with room to spare.
double covering_radius(std::span<const glm::dvec3> points, const glm::dvec3& c) {
  double r2 = 0;
  for (const auto& p : points) {
    glm::dvec3 d = p - c;
    r2 = std::max(r2, glm::dot(d, d));
  }
  return std::sqrt(r2) * (1 + 16 * kEps);
}
}  // namespace

Box3 bounding_box(std::span<const glm::dvec3> points) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box3 b{glm::dvec3(inf), glm::dvec3(-inf)};
  for (const auto& p : points) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

BoundingSphere bounding_sphere(std::span<const glm::dvec3> points) {
  if (points.empty()) return {};
  // Ritter: a far pair as the first diameter, then grow the sphere to take in each outside point.
  auto farthest = [&](const glm::dvec3& from) {
    size_t best = 0;
    double best_d = -1;
    for (size_t i = 0; i < points.size(); ++i) {
      glm::dvec3 d = points[i] - from;
      if (glm::dot(d, d) > best_d) best_d = glm::dot(d, d), best = i;
    }
    return points[best];
  };
  glm::dvec3 y = farthest(points[0]), z = farthest(y);
  glm::dvec3 c = 0.5 * (y + z);
  double r = 0.5 * glm::length(z - y);
  for (const auto& p : points) {
    double d = glm::length(p - c);
    if (d > r) {  // new sphere: through p and the far side of the old one
      double nr = 0.5 * (r + d);
      c += ((nr - r) / d) * (p - c);
      r = nr;
    }
  }
  BoundingSphere ritter{c, covering_radius(points, c)};
  Box3 box = bounding_box(points);
  glm::dvec3 mid = 0.5 * box.lo + 0.5 * box.hi;  // halves first: no overflow
  BoundingSphere boxed{mid, covering_radius(points, mid)};
  return boxed.radius < ritter.radius ? boxed : ritter;
}

bool point_in_sphere(const glm::dvec3& p, const BoundingSphere& s) {
  glm::dvec3 d = p - s.center;
  return glm::dot(d, d) <= s.radius * s.radius;
}

}  // namespace rastray::geometry
