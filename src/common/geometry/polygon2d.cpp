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
// The nearest vertex before (step n - 1) or after (step 1) vertex i at another position; i if none.
size_t distinct_neighbour(std::span<const glm::dvec2> poly, size_t i, size_t step) {
  size_t n = poly.size(), j = i;
  for (size_t k = 1; k < n; ++k) {
    j = (j + step) % n;
    if (poly[j] != poly[i]) return j;
  }
  return i;
}

// Does the path a -> b -> c (collinear) turn back at b? Compared coordinate by coordinate: exact.
bool folds_back(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  auto sign = [](double d) { return (d > 0) - (d < 0); };
  return sign(b.x - a.x) * sign(c.x - b.x) < 0 || sign(b.y - a.y) * sign(c.y - b.y) < 0;
}

// How often the sign of the edges' coordinate `axis` changes around the boundary (zeros skipped).
int direction_changes(std::span<const glm::dvec2> poly, int axis) {
  int first = 0, last = 0, changes = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    double a = poly[i][axis], b = poly[next(i, poly.size())][axis];
    int s = (b > a) - (b < a);
    if (s == 0) continue;
    if (first == 0)
      first = s;
    else if (s != last)
      ++changes;
    last = s;
  }
  return changes + (last != first ? 1 : 0);
}
}  // namespace

bool is_convex_polygon(std::span<const glm::dvec2> poly) {
  int turn = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    if (poly[i] == poly[(i + poly.size() - 1) % poly.size()]) continue;  // a repeat: its run is one corner
    const glm::dvec2 &a = poly[distinct_neighbour(poly, i, poly.size() - 1)], &b = poly[i],
                     &c = poly[distinct_neighbour(poly, i, 1)];
    int t = orient2d(a, b, c);
    if (t == 0 && folds_back(a, b, c)) return false;  // a spike (or fewer than two distinct vertices)
    if (t != 0 && turn != 0 && t != turn) return false;  // a reflex corner
    if (t != 0) turn = t;
  }
  // Turning one way all along, it winds k times; each winding reverses x (and y) twice.
  return turn != 0 && direction_changes(poly, 0) <= 2 && direction_changes(poly, 1) <= 2;
}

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
