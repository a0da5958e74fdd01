#include "common/scene/mesh_check.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <queue>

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

void count_edges(const Scene& scene, const std::vector<uint32_t>& weld, MeshCheck& result) {
  // Edges by welded endpoints: how many faces use each.
  std::map<std::array<uint32_t, 2>, size_t> edge_faces;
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
}

// first[t]: the lowest-numbered triangle with the same three welded vertices as t (t itself when unique);
// copies[f]: how many triangles have f as their first.
struct Copies {
  std::vector<uint32_t> first;
  std::vector<size_t> copies;
};

Copies group_copies(const Scene& scene, const std::vector<uint32_t>& weld, MeshCheck& result) {
  const size_t n = scene.triangles.size();
  std::vector<std::array<uint32_t, 3>> key(n);
  for (size_t i = 0; i < n; ++i) {
    const Triangle& t = scene.triangles[i];
    key[i] = {weld[t.v[0]], weld[t.v[1]], weld[t.v[2]]};
    std::sort(key[i].begin(), key[i].end());  // the same triangle in any vertex order or winding
  }
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return std::tie(key[a], a) < std::tie(key[b], b); });
  Copies c{std::vector<uint32_t>(n), std::vector<size_t>(n, 0)};
  std::vector<uint32_t> group_firsts;
  for (size_t i = 0; i < n; ++i) {
    bool starts = i == 0 || key[order[i]] != key[order[i - 1]];
    uint32_t f = starts ? order[i] : c.first[order[i - 1]];
    c.first[order[i]] = f;
    if (++c.copies[f] == 2) group_firsts.push_back(f);
  }
  std::sort(group_firsts.begin(), group_firsts.end());
  result.duplicate_groups = group_firsts.size();
  for (uint32_t f : group_firsts) {
    result.duplicate_triangles += c.copies[f];
    if (result.duplicate_examples.size() < kMaxExampleGroups) result.duplicate_examples.push_back({c.copies[f], {}});
  }
  for (uint32_t t = 0; t < n; ++t) {  // the examples' triangle numbers, in order
    auto group = std::lower_bound(group_firsts.begin(), group_firsts.end(), c.first[t]);
    if (c.copies[c.first[t]] < 2 || size_t(group - group_firsts.begin()) >= kMaxExampleGroups) continue;
    std::vector<uint32_t>& shown = result.duplicate_examples[group - group_firsts.begin()].examples;
    if (shown.size() < kMaxGroupExamples) shown.push_back(t);
  }
  return c;
}

struct Box {
  glm::dvec3 lo, hi;
};

// The kMaxExamplePairs smallest pairs seen so far: a max-heap, so the largest kept one is dropped first.
struct SmallestPairs {
  std::priority_queue<std::array<uint32_t, 2>> heap;
  void add(std::array<uint32_t, 2> pair) {
    if (heap.size() == kMaxExamplePairs && !(pair < heap.top())) return;
    heap.push(pair);
    if (heap.size() > kMaxExamplePairs) heap.pop();
  }
  std::vector<std::array<uint32_t, 2>> sorted() {
    std::vector<std::array<uint32_t, 2>> out;
    for (; !heap.empty(); heap.pop()) out.push_back(heap.top());
    std::reverse(out.begin(), out.end());
    return out;
  }
};

// Sweep and prune over the first copy of every triangle: boxes sorted by lowest x; a pair is a candidate
// while the next box starts before the current one ends, and its y and z ranges overlap too.
void find_intersections(const Scene& scene, const Copies& copies, uint64_t max_pairs, MeshCheck& result) {
  std::vector<uint32_t> order;
  for (uint32_t t = 0; t < scene.triangles.size(); ++t)
    if (copies.first[t] == t) order.push_back(t);
  auto p = [&](uint32_t v) { return glm::dvec3(scene.positions[v]); };
  std::vector<Box> boxes(scene.triangles.size());
  for (uint32_t t : order) {
    const Triangle& tri = scene.triangles[t];
    glm::dvec3 a = p(tri.v[0]), b = p(tri.v[1]), c = p(tri.v[2]);
    boxes[t] = {glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
  std::vector<bool> intersecting(scene.triangles.size(), false);
  SmallestPairs examples;
  for (size_t i = 0; i < order.size() && !result.stopped_at_budget; ++i) {
    const Box& bi = boxes[order[i]];
    for (size_t j = i + 1; j < order.size() && boxes[order[j]].lo.x <= bi.hi.x; ++j) {
      if (result.pairs_examined++ == max_pairs) {
        result.stopped_at_budget = true;
        break;
      }
      const Box& bj = boxes[order[j]];
      if (bj.lo.y > bi.hi.y || bi.lo.y > bj.hi.y || bj.lo.z > bi.hi.z || bi.lo.z > bj.hi.z) continue;
      ++result.candidate_pairs;
      const Triangle& s = scene.triangles[order[i]];
      const Triangle& t = scene.triangles[order[j]];
      if (!geometry::triangles_intersect_3d_excluding_shared(p(s.v[0]), p(s.v[1]), p(s.v[2]), p(t.v[0]), p(t.v[1]),
                                                             p(t.v[2])))
        continue;
      ++result.self_intersection_count;
      intersecting[order[i]] = intersecting[order[j]] = true;
      examples.add({std::min(order[i], order[j]), std::max(order[i], order[j])});
    }
  }
  result.pairs_examined = std::min(result.pairs_examined, max_pairs);
  result.self_intersections = examples.sorted();
  result.involved.resize(scene.triangles.size());
  for (size_t t = 0; t < scene.triangles.size(); ++t)
    result.involved[t] = intersecting[copies.first[t]] || copies.copies[copies.first[t]] > 1;
}

}  // namespace

MeshCheck check_mesh(const Scene& scene, uint64_t max_pairs_examined) {
  MeshCheck result;
  result.degenerate = scene.degenerate_inputs;
  const std::vector<uint32_t> weld = weld_positions(scene);
  count_edges(scene, weld, result);
  Copies copies = group_copies(scene, weld, result);
  find_intersections(scene, copies, max_pairs_examined, result);
  result.first_copy = std::move(copies.first);
  return result;
}

}  // namespace rastray
