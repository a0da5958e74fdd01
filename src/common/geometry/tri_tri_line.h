// Möller's triangle-triangle method step by step, for showing it: each triangle's vertices' signed
// distances to the other's plane, the two planes' common line o + v t (plane.h's plane_plane), and the
// interval of that line inside each triangle; the triangles meet iff the intervals overlap (1D). The
// interval ends are computed in double as the paper does (triangle3d.h's exact test decides by signs).
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/interval.h"
#include "common/geometry/plane.h"

namespace rastray::geometry {

struct TriTriLine {
  std::array<double, 3> dist_a{}, dist_b{};  // n_B.(a_i) - d_B and n_A.(b_i) - d_A (not normalized)
  std::optional<PlanePlaneLine> line;  // nothing when the planes are parallel (or a triangle is degenerate)
  // The line's parameter range inside each triangle, t along line->dir from line->point; only when both
  // triangles straddle (or touch) the other's plane and the line exists.
  std::optional<Interval<double>> on_a, on_b;
};
TriTriLine tri_tri_line(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b);

}  // namespace rastray::geometry
