#include "common/scene/load/face_triangulation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/geometry/ear_cut.h"
#include "common/geometry/polygon2d.h"
#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"
#include "common/scene/load/tinyobj_triangulation.h"

namespace rastray {

namespace {

// Newell's normal: twice the face's vector area (for a planar face, its normal times twice its area).
glm::dvec3 newell_normal(std::span<const glm::vec3> corners) {
  glm::dvec3 n(0);
  for (size_t i = 0; i < corners.size(); ++i) {
    glm::dvec3 a(corners[i]), b(corners[(i + 1) % corners.size()]);
    n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

// For a face whose vector area cancels out (a figure eight): the corners' turns, all counted positive.
glm::dvec3 unsigned_turns(std::span<const glm::vec3> corners) {
  glm::dvec3 n(0);
  for (size_t i = 0; i < corners.size(); ++i) {
    glm::dvec3 a(corners[i]), b(corners[(i + 1) % corners.size()]), c(corners[(i + 2) % corners.size()]);
    n += glm::abs(glm::cross(b - a, c - b));
  }
  return n;
}

}  // namespace

std::vector<glm::dvec2> project_to_dominant_plane(std::span<const glm::vec3> corners) {
  glm::dvec3 n = glm::abs(newell_normal(corners));
  if (n == glm::dvec3(0)) n = unsigned_turns(corners);
  int drop = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;
  int u = (drop + 1) % 3, v = (drop + 2) % 3;  // cyclic: seen from the dropped axis' positive side
  std::vector<glm::dvec2> out;
  out.reserve(corners.size());
  for (const glm::vec3& p : corners) out.emplace_back(double(p[u]), double(p[v]));
  return out;
}

bool triangles_tile_polygon(std::span<const glm::dvec2> poly, std::span<const std::array<int, 3>> triangles) {
  int w = geometry::polygon_winding(poly);
  if (w == 0) return false;
  std::vector<size_t> proper;  // the triangles with an inside
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& [i, j, k] = triangles[t];
    int o = geometry::orient2d(poly[i], poly[j], poly[k]);
    if (o * w < 0) return false;  // wound against the polygon: it cancels (overlaps) another one
    if (o != 0) proper.push_back(t);
  }
  // Pairs whose x ranges overlap, by a sweep over the triangles sorted by their left end.
  auto lo = [&](size_t t) {
    return std::min({poly[triangles[t][0]].x, poly[triangles[t][1]].x, poly[triangles[t][2]].x});
  };
  auto hi = [&](size_t t) {
    return std::max({poly[triangles[t][0]].x, poly[triangles[t][1]].x, poly[triangles[t][2]].x});
  };
  std::sort(proper.begin(), proper.end(), [&](size_t a, size_t b) { return lo(a) < lo(b); });
  for (size_t a = 0; a < proper.size(); ++a) {
    const auto& ta = triangles[proper[a]];
    for (size_t b = a + 1; b < proper.size() && lo(proper[b]) < hi(proper[a]); ++b) {
      const auto& tb = triangles[proper[b]];
      if (geometry::triangle_interiors_overlap_2d(poly[ta[0]], poly[ta[1]], poly[ta[2]], poly[tb[0]], poly[tb[1]],
                                                  poly[tb[2]]))
        return false;
    }
  }
  return true;
}

FaceTriangles triangulate_face(std::span<const glm::vec3> corners) {
  if (corners.size() <= 3) return {tinyobj_triangles(corners), FaceCut::Convex};
  std::vector<glm::dvec2> poly = project_to_dominant_plane(corners);
  if (geometry::is_convex_polygon(poly)) return {tinyobj_triangles(corners), FaceCut::Convex};
  std::vector<int> work(poly.size());
  std::vector<std::array<int, 3>> triangles(poly.size() - 2);
  int count = geometry::ear_cut(poly, work, triangles);
  if (count == int(poly.size()) - 2 && triangles_tile_polygon(poly, triangles)) return {triangles, FaceCut::EarCut};
  return {tinyobj_triangles(corners), FaceCut::NotSimple};
}

}  // namespace rastray
