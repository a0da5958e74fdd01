// 2D lines and segments. Line-line is the lecture's parametric form: with n perpendicular to the
// second line's direction w, t = n.(q - p) / n.u. Its relative error grows like eps / sin(angle)
// (docs/stiff_cases.md, case 3), so near-parallel lines are reported as parallel below a relative threshold;
// whether two segments meet is decided only by exact orient2d signs (predicates.h).
#pragma once
#include <glm/glm.hpp>
#include <optional>

namespace rastray::geometry {

// Lines closer to parallel than this (|sin angle|) are reported parallel: t's relative error,
// about 2 eps / |sin angle|, would exceed 1e-4 below it.
inline constexpr double kParallelSin2d = 2.5e-12;

struct LineLineHit2 {
  double t = 0, s = 0;  // p + t u == q + s w
  glm::dvec2 point{0};
};

// Where the lines p + t u and q + s w cross, or nothing when |sin angle| <= parallel_sin.
std::optional<LineLineHit2> line_line_2d(const glm::dvec2& p, const glm::dvec2& u, const glm::dvec2& q,
                                         const glm::dvec2& w, double parallel_sin = kParallelSin2d);
// Are the directions u and w exactly parallel (or one of them zero)? Exact (orient2d).
bool directions_parallel_2d(const glm::dvec2& u, const glm::dvec2& w);

// Is c on the closed segment ab? Exact.
bool point_on_segment_2d(const glm::dvec2& c, const glm::dvec2& a, const glm::dvec2& b);

// Do the closed segments a0a1 and b0b1 share a point? Exact, including touching, collinear overlap
// and zero-length segments.
bool segments_intersect_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1);

enum class SegmentRelation { Disjoint, Crossing, Touching, CollinearOverlap };
struct SegmentHit2 {
  SegmentRelation relation = SegmentRelation::Disjoint;
  double t = 0, s = 0;  // a0 + t (a1 - a0) == b0 + s (b1 - b0) at `point` (one shared point if collinear)
  glm::dvec2 point{0};
};
// How the closed segments relate (exact), and a shared point (computed in double) when they meet.
SegmentHit2 segment_segment_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1);

}  // namespace rastray::geometry
