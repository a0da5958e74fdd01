// Convex polygon tests by separating axes (Gottschalk, Lin & Manocha, "OBBTree", SIGGRAPH 1996; in 2D
// the candidate axes are the edge normals of both polygons): two closed convex polygons are disjoint
// exactly when one edge's line has the whole other polygon strictly outside. Decided by exact orient2d
// signs; a flat (collinear) polygon falls back to edge tests plus containment.
#pragma once
#include <glm/glm.hpp>
#include <span>

namespace rastray::geometry {

// Winding of a convex polygon: +1 counterclockwise, -1 clockwise, 0 flat (all vertices collinear).
int convex_polygon_winding(std::span<const glm::dvec2> poly);
// Is the polygon convex and simple? Every corner (between its nearest distinct neighbours) turns the
// same way or goes straight on, at least one turns, none folds back, and the boundary winds around once
// (its edges' x and y directions each change sign at most twice). Exact; repeated vertices allowed.
bool is_convex_polygon(std::span<const glm::dvec2> poly);
// Is p inside the closed convex polygon (either winding; repeated and collinear vertices allowed)?
bool point_in_convex_polygon(const glm::dvec2& p, std::span<const glm::dvec2> poly);

struct ConvexOverlap {
  bool overlap = false;
  int polygon = -1;  // when disjoint: 0 if an edge of `a` separates, 1 if an edge of `b` does (-1: flat input)
  int edge = -1;  // that edge, from vertex `edge` to vertex `edge + 1`
};
// Do the closed convex polygons share a point? When not, the separating edge (the witness).
ConvexOverlap convex_polygons_intersect(std::span<const glm::dvec2> a, std::span<const glm::dvec2> b);

}  // namespace rastray::geometry
