// Concave (simple) polygon triangulation by ear cutting (Meisters, "Polygons have ears", American
// Mathematical Monthly 82, 1975; O(n^3) worst case, fine for the lecture's polygons). Convexity and
// "no vertex inside the ear" are exact orient2d decisions; collinear runs and repeated vertices become
// flat (zero-area) ears, cut only when no proper ear is left, so the result is always n - 2 triangles
// whose areas sum to the polygon's (docs/stiff_cases.md, case 8). No allocation: the caller gives the buffers.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <span>

namespace rastray::geometry {

// The winding of a simple polygon: +1 counterclockwise, -1 clockwise, 0 when it has no area.
int polygon_winding(std::span<const glm::dvec2> poly);

// Triangulates the simple polygon `poly` (either winding) into `out` as vertex-index triples wound
// like the polygon. `work` needs poly.size() ints and `out` poly.size() - 2 triples. Returns the
// number of triangles (poly.size() - 2; 0 for fewer than 3 vertices), or -1 if a buffer is too small.
// A self-intersecting input still gets n - 2 triangles, but they may overlap.
int ear_cut(std::span<const glm::dvec2> poly, std::span<int> work, std::span<std::array<int, 3>> out);

}  // namespace rastray::geometry
