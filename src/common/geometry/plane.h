// Planes: half-space side (orient3d, exact), line-plane and plane-plane. Line-plane solves
// n.(o + t w) = d for t = (d - n.o) / n.w; plane-plane gives the line direction n1 x n2 and the point
// ((d1 n2 - d2 n1) x u) / |u|^2 (Ericson, "Real-Time Collision Detection", 2005, section 5.4.4).
// Both blow up near parallel (t ~ 1/cos, the point ~ 1/|n1 x n2|, docs/stiff_cases.md, cases 10 and 11), so each
// reports "parallel" below a relative threshold: scale-free, unlike an absolute epsilon.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/ray.h"

namespace rastray::geometry {

// The points x with dot(n, x) == d (n need not be unit length).
struct Plane {
  glm::dvec3 n{0, 0, 1};
  double d = 0;
};

// The plane through a, b, c with normal (b - a) x (c - a) (zero for collinear points).
Plane plane_from_points(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
// Which side of the plane through a, b, c is p on: +1 along (b - a) x (c - a), -1 against, 0 on it.
// Exact (the half-space test as the 4x4 determinant, orient3d).
int half_space_side(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p);

// |cos| between a line and a plane normal at or below which the line counts as parallel: t's relative
// error, about 3 eps / |cos|, would exceed 1e-4 below it.
inline constexpr double kParallelCos = 4e-12;
// |sin| between two plane normals at or below which the planes count as parallel: the point's error
// grows like eps / sin^2 (measured in tests/common/geometry/plane_test.cpp).
inline constexpr double kParallelSin3d = 1e-6;

struct LinePlaneHit {
  double t = 0;
  glm::dvec3 point{0};
};
// Where the line o + t w meets the plane, or nothing when |cos(w, n)| <= parallel_cos.
std::optional<LinePlaneHit> line_plane(const glm::dvec3& o, const glm::dvec3& w, const Plane& plane,
                                       double parallel_cos = kParallelCos);
// The ray's t in (t_min, t_max) where it meets the plane, if it does and is not parallel.
std::optional<double> ray_plane(const Ray& ray, const Plane& plane, double t_min, double t_max);

struct PlanePlaneLine {
  glm::dvec3 point{0};  // the point of the line closest to the origin
  glm::dvec3 dir{0};  // n1 x n2, not normalized
};
// The line where two planes meet, or nothing when |sin(n1, n2)| <= parallel_sin.
std::optional<PlanePlaneLine> plane_plane(const Plane& a, const Plane& b, double parallel_sin = kParallelSin3d);

}  // namespace rastray::geometry
