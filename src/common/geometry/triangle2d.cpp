#include "common/geometry/triangle2d.h"

#include "common/geometry/lines2d.h"
#include "common/geometry/predicates.h"

namespace rastray::geometry {

bool point_in_triangle_2d(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  int o = orient2d(a, b, c);
  if (o == 0) {  // degenerate: the triangle is the union of its (collinear) edges
    return point_on_segment_2d(p, a, b) || point_on_segment_2d(p, b, c) || point_on_segment_2d(p, c, a);
  }
  // Inside the closed triangle: no edge has p on the side opposite to the triangle's winding.
  return orient2d(a, b, p) * o >= 0 && orient2d(b, c, p) * o >= 0 && orient2d(c, a, p) * o >= 0;
}

bool point_strictly_in_triangle_2d(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  int o = orient2d(a, b, c);
  return o != 0 && orient2d(a, b, p) == o && orient2d(b, c, p) == o && orient2d(c, a, p) == o;
}

bool triangles_intersect_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& a2, const glm::dvec2& b0,
                            const glm::dvec2& b1, const glm::dvec2& b2) {
  const glm::dvec2* a[3] = {&a0, &a1, &a2};
  const glm::dvec2* b[3] = {&b0, &b1, &b2};
  // Edge tests: any pair of edges that meet.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segments_intersect_2d(*a[i], *a[(i + 1) % 3], *b[j], *b[(j + 1) % 3])) return true;
  // No edges meet: either disjoint or one triangle inside the other (one vertex decides).
  return point_in_triangle_2d(a0, b0, b1, b2) || point_in_triangle_2d(b0, a0, a1, a2);
}

bool triangle_interiors_overlap_2d(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& a2,
                                   const glm::dvec2& b0, const glm::dvec2& b1, const glm::dvec2& b2) {
  int wa = orient2d(a0, a1, a2), wb = orient2d(b0, b1, b2);
  if (wa == 0 || wb == 0) return false;  // a flat triangle has no interior
  const glm::dvec2* a[3] = {&a0, &a1, &a2};
  const glm::dvec2* b[3] = {&b0, &b1, &b2};
  // Does edge i of t (winding w) have all of u on its line or beyond it?
  auto separates = [](const glm::dvec2* const* t, int w, int i, const glm::dvec2* const* u) {
    for (int k = 0; k < 3; ++k)
      if (orient2d(*t[i], *t[(i + 1) % 3], *u[k]) * w > 0) return false;
    return true;
  };
  for (int i = 0; i < 3; ++i)
    if (separates(a, wa, i, b) || separates(b, wb, i, a)) return false;
  return true;
}

}  // namespace rastray::geometry
