#include "common/geometry/tetrahedron.h"

#include "common/geometry/predicates.h"
#include "common/geometry/triangle3d.h"

namespace rastray::geometry {

namespace {
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
}  // namespace

bool point_in_tetrahedron(const glm::dvec3& p, const Tetrahedron& t) {
  int o = orient3d(t[0], t[1], t[2], t[3]);
  if (o == 0) {  // flat: the union of its four faces covers it
    for (const auto& f : kFaces)
      if (point_in_triangle_3d(p, t[f[0]], t[f[1]], t[f[2]])) return true;
    return false;
  }
  // Replacing vertex i by p gives the sign of p's barycentric coordinate i: none may oppose o.
  for (int i = 0; i < 4; ++i) {
    Tetrahedron s = t;
    s[i] = p;
    if (orient3d(s[0], s[1], s[2], s[3]) * o < 0) return false;
  }
  return true;
}

bool tetrahedra_intersect(const Tetrahedron& a, const Tetrahedron& b) {
  for (const auto& p : a)
    if (point_in_tetrahedron(p, b)) return true;
  for (const auto& p : b)
    if (point_in_tetrahedron(p, a)) return true;
  for (const auto& e : kEdges)
    for (const auto& f : kFaces) {
      if (segment_triangle_intersect_3d(a[e[0]], a[e[1]], b[f[0]], b[f[1]], b[f[2]])) return true;
      if (segment_triangle_intersect_3d(b[e[0]], b[e[1]], a[f[0]], a[f[1]], a[f[2]])) return true;
    }
  return false;
}

}  // namespace rastray::geometry
