#include "common/geometry/lines2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry/predicates.h"

namespace rastray::geometry {

namespace {
double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Is c inside the closed bounding box of a and b? (Exact comparisons.)
bool in_box(const glm::dvec2& c, const glm::dvec2& a, const glm::dvec2& b) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

// Parameter of c along a + t (b - a), for c known to be on the segment's line.
double param_on(const glm::dvec2& c, const glm::dvec2& a, const glm::dvec2& b) {
  glm::dvec2 d = b - a;
  double dd = glm::dot(d, d);
  return dd > 0 ? glm::dot(c - a, d) / dd : 0.0;
}
}  // namespace

std::optional<LineLineHit2> line_line_2d(const glm::dvec2& p, const glm::dvec2& u, const glm::dvec2& q,
                                         const glm::dvec2& w, double parallel_sin) {
  double den = cross(u, w);  // n.u with n = perp(w) = (-w.y, w.x)
  if (!(std::abs(den) > parallel_sin * glm::length(u) * glm::length(w))) return std::nullopt;  // NaN: parallel too
  glm::dvec2 qp = q - p;
  LineLineHit2 hit;
  hit.t = cross(qp, w) / den;  // n.(q - p) / n.u
  hit.s = cross(qp, u) / den;
  hit.point = p + hit.t * u;
  return hit;
}

bool directions_parallel_2d(const glm::dvec2& u, const glm::dvec2& w) {
  return orient2d(glm::dvec2(0), u, w) == 0;  // det[u; w] exactly zero
}

bool point_on_segment_2d(const glm::dvec2& c, const glm::dvec2& a, const glm::dvec2& b) {
  return orient2d(a, b, c) == 0 && in_box(c, a, b);  // on the line, and between the ends
}

bool segments_intersect_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1) {
  int o1 = orient2d(a0, a1, b0), o2 = orient2d(a0, a1, b1);
  int o3 = orient2d(b0, b1, a0), o4 = orient2d(b0, b1, a1);
  if (o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0) {
    // All four points on one line (or a segment is a point): the 1D extents must overlap.
    return std::max(std::min(a0.x, a1.x), std::min(b0.x, b1.x)) <=
               std::min(std::max(a0.x, a1.x), std::max(b0.x, b1.x)) &&
           std::max(std::min(a0.y, a1.y), std::min(b0.y, b1.y)) <= std::min(std::max(a0.y, a1.y), std::max(b0.y, b1.y));
  }
  // Each segment's ends on opposite closed sides of the other's line.
  return o1 * o2 <= 0 && o3 * o4 <= 0;
}

SegmentHit2 segment_segment_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1) {
  SegmentHit2 hit;
  if (!segments_intersect_2d(a0, a1, b0, b1)) return hit;
  int o1 = orient2d(a0, a1, b0), o2 = orient2d(a0, a1, b1);
  int o3 = orient2d(b0, b1, a0), o4 = orient2d(b0, b1, a1);
  if (o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0) {
    hit.relation = SegmentRelation::CollinearOverlap;
    // One shared point: an endpoint of one segment that lies on the other.
    glm::dvec2 p = in_box(a0, b0, b1) ? a0 : in_box(a1, b0, b1) ? a1 : b0;
    hit.point = p;
    hit.t = param_on(p, a0, a1);
    hit.s = param_on(p, b0, b1);
    return hit;
  }
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) {
    // An endpoint lies on the other segment: report it exactly.
    hit.relation = SegmentRelation::Touching;
    glm::dvec2 p = o1 == 0 ? b0 : o2 == 0 ? b1 : o3 == 0 ? a0 : a1;
    hit.point = p;
    hit.t = o3 == 0 ? 0.0 : o4 == 0 ? 1.0 : param_on(p, a0, a1);
    hit.s = o1 == 0 ? 0.0 : o2 == 0 ? 1.0 : param_on(p, b0, b1);
    return hit;
  }
  hit.relation = SegmentRelation::Crossing;
  glm::dvec2 u = a1 - a0, w = b1 - b0, qp = b0 - a0;
  double den = cross(u, w);  // nonzero in exact arithmetic: the segments cross properly
  if (den == 0) den = std::numeric_limits<double>::min();  // rounding made it vanish: keep t finite
  hit.t = std::clamp(cross(qp, w) / den, 0.0, 1.0);
  hit.s = std::clamp(cross(qp, u) / den, 0.0, 1.0);
  hit.point = a0 + hit.t * u;
  return hit;
}

}  // namespace rastray::geometry
