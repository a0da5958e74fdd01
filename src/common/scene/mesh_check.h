// A mesh's health: degenerate triangles, non-manifold edges, coincident copies of one triangle, and
// self-intersecting triangle pairs. Self-intersections and copies are where the two loops' depth
// tie-breaking shows in the diff.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "common/scene/scene.h"

namespace rastray {

// What is kept of lists that can grow as n^2 (pairs) or n (groups): counts are exact, examples are the first few.
inline constexpr size_t kMaxExamplePairs = 1000;  // the pairs with the smallest triangle numbers
inline constexpr size_t kMaxExampleGroups = 100;  // the groups whose first copy comes first
inline constexpr size_t kMaxGroupExamples = 8;  // triangle numbers shown per group
// Box pairs the sweep looks at before it stops: about 20 s of exact tests at about 0.4 us a pair when
// every triangle crosses every other (5 000 of them are 1.25 * 10^7 pairs, 6 s; 10 000 reach the limit).
// Past it the counts are lower bounds, and the report says so.
inline constexpr uint64_t kMaxPairsExamined = 50'000'000;

// Triangles with the same three vertex positions (in any order): one group, not n^2 pairs.
struct DuplicateGroup {
  size_t size = 0;  // how many copies
  std::vector<uint32_t> examples;  // scene triangle numbers of the first kMaxGroupExamples copies, in order
};

struct MeshCheck {
  std::vector<uint32_t> degenerate;  // input triangle numbers (zero area, dropped at load)
  std::vector<std::array<uint32_t, 2>> non_manifold_edges;  // vertex positions' indices of edges used by > 2 faces
  size_t boundary_edges = 0;  // edges used by one face (an open mesh)

  size_t duplicate_groups = 0;  // groups of 2 or more coincident triangles
  size_t duplicate_triangles = 0;  // triangles in those groups
  std::vector<DuplicateGroup> duplicate_examples;  // the first kMaxExampleGroups groups
  std::vector<uint32_t> first_copy;  // per scene triangle: the lowest-numbered one with its vertices (itself if unique)

  // Pairs of distinct triangles (one triangle stands for each group of copies) meeting off their shared vertices.
  size_t self_intersection_count = 0;
  std::vector<std::array<uint32_t, 2>> self_intersections;  // the first kMaxExamplePairs pairs, sorted
  std::vector<bool> involved;  // per scene triangle: a copy of another, or a copy of one in an intersecting pair

  size_t candidate_pairs = 0;  // box-overlapping pairs given the exact test
  uint64_t pairs_examined = 0;  // pairs the sweep looked at (x ranges overlap)
  bool stopped_at_budget = false;  // the sweep reached kMaxPairsExamined: the counts above are lower bounds
};

// Edges are matched by exact vertex position, so seams that duplicate vertices for uvs or normals
// are still one edge. Candidate pairs come from a sweep over boxes sorted by their lowest x; each
// candidate gets the exact test geometry::triangles_intersect_3d_excluding_shared.
MeshCheck check_mesh(const Scene& scene, uint64_t max_pairs_examined = kMaxPairsExamined);

}  // namespace rastray
