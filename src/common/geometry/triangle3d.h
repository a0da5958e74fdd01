// 3D triangle-triangle intersection, for meshes' self-intersection checks.
//   triangles_intersect_3d        Möller's interval method ("A Fast Triangle-Triangle Intersection
//                                 Test", JGT 2(2), 1997) with every decision an exact sign: the plane
//                                 rejections and the coplanar case by orient3d/orient2d, and the
//                                 interval overlap on the planes' common line by two orient3d signs
//                                 (Guigue & Devillers, "Fast and Robust Triangle-Triangle Overlap Test
//                                 Using Orientation Predicates", JGT 8(1), 2003). Exact.
//   triangles_intersect_3d_moller the same with the interval ends computed in double, as the paper
//                                 does (signs still exact): wrong only when the triangles nearly touch.
// Closed triangles: touching counts. Degenerate (collinear) triangles are handled as segments.
// docs/stiff_cases.md, case 19.
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

// Is the triangle abc degenerate: are its vertices exactly collinear (or repeated)?
bool triangle_degenerate_3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
// Is p in the closed triangle abc (in its plane and inside)? Exact.
bool point_in_triangle_3d(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
// Do the closed segment pq and the closed triangle abc share a point? Exact.
bool segment_triangle_intersect_3d(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b,
                                   const glm::dvec3& c);
// Do the closed segments pq and rs share a point? Exact.
bool segments_intersect_3d(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r, const glm::dvec3& s);

// Do the closed triangles a0a1a2 and b0b1b2 share a point? Exact.
bool triangles_intersect_3d(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2, const glm::dvec3& b0,
                            const glm::dvec3& b1, const glm::dvec3& b2);
// Möller's method with double-precision interval ends (exact signs), for comparison with the above.
bool triangles_intersect_3d_moller(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2,
                                   const glm::dvec3& b0, const glm::dvec3& b1, const glm::dvec3& b2);
// For self-intersection checks of a mesh: do the triangles meet anywhere other than at the vertices
// (one or two, compared by exact position) that they share? Neighbours meeting only along their shared
// edge or at their shared vertex do not count; folded-over coplanar neighbours and duplicates do.
// Without shared vertices this is triangles_intersect_3d. A degenerate triangle sharing a vertex
// returns false (a mesh check reports it as degenerate instead). Exact.
bool triangles_intersect_3d_excluding_shared(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2,
                                             const glm::dvec3& b0, const glm::dvec3& b1, const glm::dvec3& b2);

}  // namespace rastray::geometry
