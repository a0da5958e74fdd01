// The fast rasterizer's pixel loop: screen triangles binned into tiles, edge functions, z-buffer.
#pragma once
#include <array>
#include <limits>
#include <vector>

#include "common/camera.h"
#include "common/framebuffer.h"
#include "raster/raster_triangles.h"
#include "raster/triangle_setup.h"
#include "raster/uninitialized.h"

namespace rastray::raster {

inline constexpr int kTileSize = 32;  // tile side in pixels: a tile's depths stay in cache while its triangles run

// The visibility buffer: per pixel the closest depth, which RasterTriangle, and its barycentrics.
// (Uninitialized: empty_visibility fills them, in parallel, with no zeroing first.)
struct VisibilityBuffer {
  int width = 0, height = 0;
  std::vector<double, Uninitialized<double>> depth;          // eye depth, +inf where empty
  std::vector<uint32_t, Uninitialized<uint32_t>> source;     // RasterTriangle index, kNoPrim where empty
  std::vector<glm::dvec2, Uninitialized<glm::dvec2>> bary;   // (b1, b2) of the RasterTriangle; empty when depth_only
};
// An empty buffer: every depth +inf, every source kNoPrim, bary (0, 0); filled by `threads` threads.
VisibilityBuffer empty_visibility(int width, int height, bool depth_only, int threads = 1);

// Every triangle set up for the view, in parallel: 0, 1 or 2 screen triangles each, in the triangles' order.
struct ScreenTriangles {
  std::vector<std::array<ScreenTriangle, 2>> triangles;
  std::vector<uint8_t> made;  // how many of triangles[i] are valid
};
ScreenTriangles setup_triangles(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads);

// What the pixel body found: pixel centre inside, and then the depth test's outcome at the interpolated depth.
struct ZTest {
  bool covered = false;
  bool passed = false;
  double depth = std::numeric_limits<double>::quiet_NaN();
};

// The loop body: screen triangle `t` (drawing primitive `prim`) at pixel (x, y): coverage by the edge functions,
// perspective-correct interpolation, the depth test, and on a pass the write into `vb`.
inline ZTest draw_pixel(const ScreenTriangle& t, uint32_t prim, int x, int y,
                        const std::vector<RasterTriangle>& triangles, double far_plane, bool depth_only,
                        VisibilityBuffer& vb, Counters& k) {
  ++k.intersection_tests;
  Coverage c = coverage(t, {x + 0.5, y + 0.5});
  if (!c.inside) return {};
  Interpolated v = interpolate(t, c);
  size_t i = size_t(y) * vb.width + x;
  // Depth test: closer wins; an equal depth goes to the lower primitive id, as in the raycaster.
  uint32_t current = vb.source[i] == kNoPrim ? kNoPrim : triangles[vb.source[i]].prim;
  bool pass = v.depth < far_plane && (v.depth < vb.depth[i] || (v.depth == vb.depth[i] && prim < current));
  if (!pass) {
    ++k.depth_tests_failed;
    return {true, false, v.depth};
  }
  ++k.depth_tests_passed;
  vb.depth[i] = v.depth;
  vb.source[i] = t.source;
  if (!depth_only) vb.bary[i] = v.bary;
  return {true, true, v.depth};
}

// The binned, tiled pixel loop (tiles in parallel) over triangles [first, end) of `setup`, into `vb`; counts
// set-up, culling and tests into `counters`. Per pixel the triangles come in their order, as one by one.
void draw_binned(const ScreenTriangles& setup, size_t first, const std::vector<RasterTriangle>& triangles,
                 const CameraFrame& view, int threads, bool depth_only, VisibilityBuffer& vb, Counters& counters);

// Draws `triangles` as seen by `view` (near clip, tiles, top-left rule, z-buffer with ties to the lower
// primitive id). depth_only skips the barycentrics (shadow maps).
// With `subset` (indices into `triangles`, increasing), only those are drawn and the others count as culled.
// Same visibility buffer and counts as setup_triangles + draw_binned, in half their memory.
VisibilityBuffer rasterize(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                           bool depth_only, Counters& counters, const std::vector<uint32_t>* subset = nullptr);

}  // namespace rastray::raster
