// A mesh's health: degenerate triangles, non-manifold edges, self-intersecting triangle pairs.
// Self-intersections are where the two loops' depth tie-breaking shows in the diff.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "common/scene.h"

namespace rastray {

struct MeshCheck {
  std::vector<uint32_t> degenerate;                        // input triangle numbers (zero area, dropped at load)
  std::vector<std::array<uint32_t, 2>> non_manifold_edges;  // vertex positions' indices of edges used by > 2 faces
  std::vector<std::array<uint32_t, 2>> self_intersections;  // scene triangle pairs meeting off their shared vertices
  size_t boundary_edges = 0;                               // edges used by one face (an open mesh)
  size_t candidate_pairs = 0;                              // box-overlapping pairs given the exact test
};

// Edges are matched by exact vertex position, so seams that duplicate vertices for uvs or normals
// are still one edge. Candidate pairs come from a sweep over boxes sorted by their lowest x; each
// candidate gets the exact test geometry::triangles_intersect_3d_excluding_shared.
MeshCheck check_mesh(const Scene& scene);

}  // namespace rastray
