// 2D triangles: point in triangle by three half-plane tests, and triangle-triangle overlap by the
// lecture's edge tests plus the one-inside-the-other case that edge tests miss. Every decision is an
// exact orient2d sign (predicates.h), so shared edges and vertices on edges are classified
// consistently (docs/stiff_cases.md, case 7). Triangles may wind either way and may be degenerate.
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

// Is p inside the closed triangle abc (on an edge counts)? A degenerate triangle is its segments.
bool point_in_triangle_2d(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
// Is p strictly inside the triangle abc (not on its boundary)? False for a degenerate triangle.
bool point_strictly_in_triangle_2d(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
// Do the closed triangles a0a1a2 and b0b1b2 share a point (touching counts)?
bool triangles_intersect_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& a2, const glm::dvec2& b0,
                            const glm::dvec2& b1, const glm::dvec2& b2);

// Do the open triangles (their interiors) share a point? Touching along an edge or at a vertex does not
// count, and a degenerate triangle has no interior. Separating axes: they are apart exactly when one
// edge's line has the whole other triangle on its closed outer side.
bool triangle_interiors_overlap_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& a2,
                                   const glm::dvec2& b0, const glm::dvec2& b1, const glm::dvec2& b2);

}  // namespace rastray::geometry
