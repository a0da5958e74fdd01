#include "common/geometry/polygon2d.h"

#include "common/geometry/lines2d.h"
#include "common/geometry/predicates.h"

namespace rastray::geometry {

namespace {
size_t next(size_t i, size_t n) { return i + 1 == n ? 0 : i + 1; }

// Does the edge i of a (winding w) have every vertex of b strictly outside its line?
bool edge_separates(std::span<const glm::dvec2> a, int w, size_t i, std::span<const glm::dvec2> b) {
  const glm::dvec2 &p = a[i], &q = a[next(i, a.size())];
  if (p == q) return false;  // a repeated vertex is no edge
  for (const glm::dvec2& v : b)
    if (orient2d(p, q, v) * w >= 0) return false;  // v on the inner side or on the line
  return true;
}

// The general test for any (even flat) convex polygons: edges meet, or one contains the other.
bool polygons_meet_by_edges(std::span<const glm::dvec2> a, std::span<const glm::dvec2> b) {
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j)
      if (segments_intersect_2d(a[i], a[next(i, a.size())], b[j], b[next(j, b.size())])) return true;
  return point_in_convex_polygon(a[0], b) || point_in_convex_polygon(b[0], a);
}
}  // namespace

int convex_polygon_winding(std::span<const glm::dvec2> poly) {
  // In a convex polygon every fan triangle (v0, vi, vi+1) has the winding's sign or is flat.
  for (size_t i = 1; i + 1 < poly.size(); ++i)
    if (int o = orient2d(poly[0], poly[i], poly[i + 1])) return o;
  return 0;
}

bool point_in_convex_polygon(const glm::dvec2& p, std::span<const glm::dvec2> poly) {
  if (poly.empty()) return false;
  int w = convex_polygon_winding(poly);
  if (w == 0) {  // flat: the union of its edges
    for (size_t i = 0; i < poly.size(); ++i)
      if (point_on_segment_2d(p, poly[i], poly[next(i, poly.size())])) return true;
    return false;
  }
  for (size_t i = 0; i < poly.size(); ++i)
    if (orient2d(poly[i], poly[next(i, poly.size())], p) * w < 0) return false;  // outside this edge's half-plane
  return true;
}

ConvexOverlap convex_polygons_intersect(std::span<const glm::dvec2> a, std::span<const glm::dvec2> b) {
  ConvexOverlap r;
  if (a.empty() || b.empty()) return r;
  int wa = convex_polygon_winding(a), wb = convex_polygon_winding(b);
  if (wa == 0 || wb == 0) {
    r.overlap = polygons_meet_by_edges(a, b);
    return r;
  }
  // Separating axes: the edge normals of a, then of b.
  for (size_t i = 0; i < a.size(); ++i)
    if (edge_separates(a, wa, i, b)) return {false, 0, int(i)};
  for (size_t i = 0; i < b.size(); ++i)
    if (edge_separates(b, wb, i, a)) return {false, 1, int(i)};
  r.overlap = true;
  return r;
}

}  // namespace rastray::geometry
