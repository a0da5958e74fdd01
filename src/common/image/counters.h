// What a frame's loops did, counted: tests, visits, triangles.
#pragma once
#include <cstdint>

namespace rastray {

// Work counters; summed over threads, so they do not depend on the thread count.
struct Counters {
  uint64_t intersection_tests = 0;  // ray-triangle / ray-sphere / coverage tests
  uint64_t depth_tests_passed = 0;
  uint64_t depth_tests_failed = 0;
  uint64_t shadow_rays = 0;  // or shadow-map lookups in the rasterizer
  uint64_t bvh_nodes_visited = 0;  // acceleration-structure steps: BVH / kd-tree nodes, grid cells, object bounds
  uint64_t triangles_setup = 0;  // triangles that reached the pixel loop
  uint64_t triangles_culled = 0;  // degenerate, off screen or clipped away entirely
  uint64_t block_tests = 0;  // the rasterizer's whole-tile / whole-block edge tests (no pixel's own)

  Counters& operator+=(const Counters& o) {
    intersection_tests += o.intersection_tests;
    depth_tests_passed += o.depth_tests_passed;
    depth_tests_failed += o.depth_tests_failed;
    shadow_rays += o.shadow_rays;
    bvh_nodes_visited += o.bvh_nodes_visited;
    triangles_setup += o.triangles_setup;
    triangles_culled += o.triangles_culled;
    block_tests += o.block_tests;
    return *this;
  }
};

}  // namespace rastray
