// Convex polyhedra as intersections of half-spaces n.x <= d: point inside, and ray against the
// polyhedron by clipping the ray's parameter interval against each plane in turn (Cyrus & Beck 1978;
// Haines, "Fast Ray-Convex Polyhedron Intersection", Graphics Gems II, 1991). Floating point: each
// t = (d - n.o) / n.w carries a rounding error bounded in the tests (polyhedron_test.cpp).
#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <span>

#include "common/geometry/plane.h"
#include "common/geometry/ray.h"

namespace rastray::geometry {

// Is p in every closed half-space n.x <= d? (Outward normals.)
bool point_in_convex_polyhedron(const glm::dvec3& p, std::span<const Plane> planes);

struct ConvexHit {
  double t_enter = 0, t_exit = 0;  // the ray's parameter range inside, clipped to [t_min, t_max]
  int face_enter = -1, face_exit = -1;  // the planes that bound it (-1: t_min or t_max did)
};
// Where the ray, t in [t_min, t_max], is inside the polyhedron (outward normals), if anywhere.
std::optional<ConvexHit> ray_convex_polyhedron(const Ray& ray, std::span<const Plane> planes, double t_min,
                                               double t_max);

}  // namespace rastray::geometry
