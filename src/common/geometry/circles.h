// Circle-circle (2D) and sphere-sphere (3D) overlap of closed discs/balls: |c1 - c2| <= r1 + r2,
// decided exactly. Squared distances overflow in float near 1.8e19 and in double near 1.3e154
// (docs/stiff_cases.md, case 5), so inputs are first scaled by a power of two (exact); a floating-point filter
// with a stated error bound answers most calls, and an exact expansion sum (Shewchuk 1997) the rest.
// Tangent circles therefore count as overlapping whatever their magnitude. Radii must be >= 0.
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

// Do the closed discs (c1, r1) and (c2, r2) share a point? Exact.
bool circles_overlap(const glm::dvec2& c1, double r1, const glm::dvec2& c2, double r2);
// Do the closed balls (c1, r1) and (c2, r2) share a point? Exact.
bool spheres_overlap(const glm::dvec3& c1, double r1, const glm::dvec3& c2, double r2);

// The textbook |c1 - c2|^2 <= (r1 + r2)^2 in float, for comparison: overflows, rounds tangents away.
bool circles_overlap_naive(const glm::vec2& c1, float r1, const glm::vec2& c2, float r2);

}  // namespace rastray::geometry
