// Exact decisions about a ray o + t d and triangles, on the very doubles the renderers hold: which side of
// an edge the ray passes, and which of two planes it meets first. Both loops take these wherever their
// own rounded values are too close to call, so they can only disagree where the exact answer is a tie
// (docs/conventions.md, "Who owns a pixel"); compare's referee uses them to say which side is right.
// Exact for every finite input whose products neither overflow nor underflow (expansion arithmetic,
// common/geometry/expansion.h); a floating-point filter answers first where it can.
#pragma once
#include <array>
#include <glm/glm.hpp>

#include "common/geometry/ray.h"

namespace rastray::geometry {

using TrianglePoints = std::array<glm::dvec3, 3>;

// Sign (-1, 0, +1) of det[a - o, b - o, d]: +1 when the ray passes the directed edge a -> b
// counterclockwise (seen from the origin looking along d). Zero: the ray meets the edge's line.
int ray_edge_orientation(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b);

// The same with the ray's tie rule: an exact zero is decided by the nudged direction d + e tie_first +
// e^2 tie_second (the sign of det[a - o, b - o, tie_first], then of tie_second). Zero only when the edge's
// line passes through the origin along all three directions (a degenerate edge or one through the eye).
int ray_edge_side(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b);

// Does the ray pass through the closed triangle (edges decided by ray_edge_side), whichever way it winds?
// The plane may lie on either side of the origin: the caller checks t.
bool ray_crosses_triangle(const Ray& ray, const TrianglePoints& tri);

// Sign of t1 - t2, where the ray meets the plane of triangle k at o + t_k d: which plane comes first.
// Both planes must not contain the direction (det[b - a, c - a, d] != 0, as for any hit).
int compare_plane_hits(const Ray& ray, const TrianglePoints& tri1, const TrianglePoints& tri2);

// How close two rounded hit distances must be for the loops to compare them exactly instead: relative to
// the larger. A renderer's hit distance is within this of the exact one except on triangles of a millionth
// of a pixel or grazing within 1e-5 rad (docs/conventions.md says what happens there).
inline constexpr double kDepthTieRelative = 1e-9;
inline bool depths_too_close(double t1, double t2) {
  double a1 = t1 < 0 ? -t1 : t1, a2 = t2 < 0 ? -t2 : t2;
  double diff = t1 - t2;
  return (diff < 0 ? -diff : diff) <= kDepthTieRelative * (a1 > a2 ? a1 : a2);
}

}  // namespace rastray::geometry
