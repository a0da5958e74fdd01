#include "common/mesh_check.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "common/geometry/triangle3d.h"

namespace rastray {

namespace {

// Vertex ids by exact position: the i-th distinct position gets id i.
std::vector<uint32_t> weld_positions(const Scene& scene) {
  std::map<std::array<float, 3>, uint32_t> ids;
  std::vector<uint32_t> weld(scene.positions.size());
  for (size_t i = 0; i < scene.positions.size(); ++i) {
    const glm::vec3& p = scene.positions[i];
    weld[i] = ids.emplace(std::array<float, 3>{p.x, p.y, p.z}, uint32_t(ids.size())).first->second;
  }
  return weld;
}

struct Box {
  glm::dvec3 lo, hi;
};

}  // namespace

MeshCheck check_mesh(const Scene& scene) {
  MeshCheck result;
  result.degenerate = scene.degenerate_inputs;
  const std::vector<uint32_t> weld = weld_positions(scene);

  // Edges by welded endpoints: how many faces use each.
  std::map<std::array<uint32_t, 2>, int> edge_faces;
  for (const Triangle& t : scene.triangles) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = weld[t.v[k]], b = weld[t.v[(k + 1) % 3]];
      if (a == b) continue;
      ++edge_faces[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [edge, faces] : edge_faces) {
    if (faces > 2) result.non_manifold_edges.push_back(edge);
    if (faces == 1) ++result.boundary_edges;
  }

  // Sweep and prune: boxes sorted by lowest x; a pair is a candidate while the next box starts before
  // the current one ends, and its y and z ranges overlap too.
  const size_t n = scene.triangles.size();
  std::vector<Box> boxes(n);
  for (size_t i = 0; i < n; ++i) {
    const Triangle& t = scene.triangles[i];
    glm::dvec3 a = scene.positions[t.v[0]], b = scene.positions[t.v[1]], c = scene.positions[t.v[2]];
    boxes[i] = {glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
  }
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
  for (size_t i = 0; i < n; ++i) {
    const Box& bi = boxes[order[i]];
    for (size_t j = i + 1; j < n && boxes[order[j]].lo.x <= bi.hi.x; ++j) {
      const Box& bj = boxes[order[j]];
      if (bj.lo.y > bi.hi.y || bi.lo.y > bj.hi.y || bj.lo.z > bi.hi.z || bi.lo.z > bj.hi.z) continue;
      ++result.candidate_pairs;
      const Triangle& s = scene.triangles[order[i]];
      const Triangle& t = scene.triangles[order[j]];
      auto p = [&](uint32_t v) { return glm::dvec3(scene.positions[v]); };
      if (geometry::triangles_intersect_3d_excluding_shared(p(s.v[0]), p(s.v[1]), p(s.v[2]), p(t.v[0]), p(t.v[1]), p(t.v[2])))
        result.self_intersections.push_back({std::min(order[i], order[j]), std::max(order[i], order[j])});
    }
  }
  std::sort(result.self_intersections.begin(), result.self_intersections.end());
  return result;
}

}  // namespace rastray
