// The fast rasterizer's pixel loop: screen triangles binned into tiles, edge functions, z-buffer.
#pragma once
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "common/geometry/ray_exact.h"
#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/shading/drawn_triangles.h"
#include "raster/depth_format.h"
#include "raster/edge_arithmetic.h"
#include "raster/pixel_rules.h"
#include "raster/pixel_walk.h"
#include "raster/triangle_setup.h"
#include "common/util/uninitialized.h"

namespace rastray::raster {

inline constexpr int kTileSize = 32;  // tile side in pixels: a tile's depths stay in cache while its triangles run

// The visibility buffer: per pixel the closest depth, which RasterTriangle, and its barycentrics.
// (Uninitialized: empty_visibility fills them, in parallel, with no zeroing first.)
struct VisibilityBuffer {
  int width = 0, height = 0;
  int x0 = 0, y0 = 0;  // the view's pixel held at index 0 (a scissored buffer holds only its rectangle)
  size_t index(int x, int y) const { return size_t(y - y0) * size_t(width) + size_t(x - x0); }
  std::vector<double, Uninitialized<double>> depth;  // eye depth, +inf where empty
  std::vector<uint32_t, Uninitialized<uint32_t>> source;  // RasterTriangle index, kNoPrim where empty
  std::vector<glm::dvec2, Uninitialized<glm::dvec2>> bary;  // (b1, b2) of the RasterTriangle; empty when depth_only
  std::vector<float, Uninitialized<float>> key;  // the depth test's stored value (depth_format.h), +inf where empty;
      // only for a depth format other than the eye depth
};
// An empty buffer: every depth and key +inf, every source kNoPrim, bary (0, 0); filled by `threads` threads.
VisibilityBuffer empty_visibility(int width, int height, bool depth_only, int threads = 1, bool keyed = false);
// The same over only the pixels of `r` (index(x, y) for x0 <= x <= x1, y0 <= y <= y1).
VisibilityBuffer empty_visibility(const PixelRect& r, bool depth_only, int threads = 1, bool keyed = false);

// Every triangle set up for the view, in parallel: 0, 1 or 2 screen triangles each, in the triangles' order.
struct ScreenTriangles {
  std::vector<std::array<ScreenTriangle, 2>> triangles;
  std::vector<uint8_t> made;  // how many of triangles[i] are valid
};
ScreenTriangles setup_triangles(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                                const PixelRules& rules = {});

// What the pixel body found: pixel centre inside, and then the depth test's outcome at the interpolated depth.
struct ZTest {
  bool covered = false;
  bool passed = false;
  double depth = std::numeric_limits<double>::quiet_NaN();
};

// What a pixel body needs besides the triangle and the pixel: the triangles (for the primitive ids of the
// depth test's ties), the view's planes, whether only depths are kept, and the rules.
struct PixelPass {
  const std::vector<RasterTriangle>& triangles;
  double near_plane, far_plane;
  bool depth_only;
  PixelRules rules;
  // The camera whose pixel rays decide, exactly, what rounding leaves too close to call (edges within their
  // bound, depths within kDepthTieRelative): the raycaster's questions on the raycaster's numbers, so the two
  // loops can only disagree where the exact answer is a tie. Null: rounded answers only (the shadow maps).
  const CameraFrame* exact_view = nullptr;
};

// Coverage decided again where an edge value is within t.edge_bound of zero: on such an edge, the side of the
// source edge the pixel's camera ray passes (geometry/ray_exact.h, tie rule included); elsewhere as rounded.
bool inside_exactly(const ScreenTriangle& t, const Coverage& c, int x, int y, const PixelPass& pass);
inline bool near_an_edge(const ScreenTriangle& t, const Coverage& c) {
  const double bound = t.edge_bound;
  return (t.world_edge[0] >= 0 && std::abs(c.e[0]) <= bound) || (t.world_edge[1] >= 0 && std::abs(c.e[1]) <= bound) ||
         (t.world_edge[2] >= 0 && std::abs(c.e[2]) <= bound);
}
// Does triangle `t` come before the pixel's stored triangle `stored` (a RasterTriangle index), their depths too
// close to call? Their planes along the pixel's camera ray, exactly; equal planes: the lower primitive id.
bool in_front_exactly(const ScreenTriangle& t, uint32_t stored, int x, int y, const PixelPass& pass);

// Where a pixel body writes: the visibility buffer and the counts of tests.
struct PixelTarget {
  VisibilityBuffer& vb;
  Counters& counters;
};

// The default loop body: screen triangle `t` (drawing primitive `prim`) at pixel (x, y): coverage by the edge
// functions, perspective-correct interpolation, the depth test, and on a pass the write into target.vb.
inline ZTest draw_pixel_default(const ScreenTriangle& t, uint32_t prim, int x, int y, const PixelPass& pass,
                                const PixelTarget& target) {
  VisibilityBuffer& vb = target.vb;
  Counters& k = target.counters;
  ++k.intersection_tests;
  Coverage c = coverage(t, {x + 0.5, y + 0.5});
  if (pass.exact_view && near_an_edge(t, c)) c.inside = inside_exactly(t, c, x, y, pass);
  if (!c.inside) return {};
  Interpolated v = interpolate(t, c);
  const size_t i = vb.index(x, y);
  // Depth test: closer wins; an equal depth goes to the lower primitive id, as in the raycaster; depths too
  // close to call are ordered exactly (as the raycasters' closer() does).
  uint32_t current = vb.source[i] == kNoPrim ? kNoPrim : pass.triangles[vb.source[i]].prim;
  bool passed = v.depth < pass.far_plane &&
                (pass.exact_view && current != kNoPrim && geometry::depths_too_close(v.depth, vb.depth[i])
                     ? in_front_exactly(t, vb.source[i], x, y, pass)
                     : v.depth < vb.depth[i] || (v.depth == vb.depth[i] && prim < current));
  if (!passed) {
    ++k.depth_tests_failed;
    return {true, false, v.depth};
  }
  ++k.depth_tests_passed;
  vb.depth[i] = v.depth;
  vb.source[i] = t.source;
  if (!pass.depth_only) vb.bary[i] = v.bary;
  return {true, true, v.depth};
}

// The loop body of the variants (PixelRules other than the default body): coverage by the edge functions of
// E, perspective-correct or affine interpolation, and the depth test on the stored format's key (ties, equal
// keys, to the lower primitive id as above). The eye depth written is the interpolated one in every format.
template <EdgeFunctions E>
inline ZTest draw_pixel_variant(const ScreenTriangle& t, uint32_t prim, int x, int y, const PixelPass& pass,
                                const PixelTarget& target) {
  VisibilityBuffer& vb = target.vb;
  Counters& k = target.counters;
  ++k.intersection_tests;
  Coverage c = coverage_as<E>(t, {x + 0.5, y + 0.5});
  if (!c.inside) return {};
  Interpolated v = pass.rules.perspective ? interpolate(t, c) : interpolate_affine(t, c);
  const size_t i = vb.index(x, y);
  uint32_t current = vb.source[i] == kNoPrim ? kNoPrim : pass.triangles[vb.source[i]].prim;
  const bool keyed = pass.rules.keyed();
  const float key = keyed ? depth_key(pass.rules.depth, v.depth, pass.near_plane, pass.far_plane) : 0.0f;
  bool closer = keyed ? key < vb.key[i] || (key == vb.key[i] && prim < current)
                      : v.depth < vb.depth[i] || (v.depth == vb.depth[i] && prim < current);
  if (!(v.depth < pass.far_plane && closer)) {
    ++k.depth_tests_failed;
    return {true, false, v.depth};
  }
  ++k.depth_tests_passed;
  vb.depth[i] = v.depth;
  if (keyed) vb.key[i] = key;
  vb.source[i] = t.source;
  if (!pass.depth_only) vb.bary[i] = v.bary;
  return {true, true, v.depth};
}

// Calls body(f) with the pixel body for pass.rules, a callable (t, prim, x, y, target) -> ZTest:
// draw_pixel_default for the default rules, draw_pixel_variant<E> otherwise. A loop chooses once, not per pixel.
template <class F>
void with_pixel_body(const PixelPass& pass, F body) {
  if (pass.rules.default_body()) {
    // The pass by value: the loop reads its fields from the body itself, as from locals.
    return body([pass](const ScreenTriangle& t, uint32_t prim, int x, int y, const PixelTarget& target) {
      return draw_pixel_default(t, prim, x, y, pass, target);
    });
  }
  auto variant = [&pass](auto e) {
    return [&pass](const ScreenTriangle& t, uint32_t prim, int x, int y, const PixelTarget& target) {
      return draw_pixel_variant<decltype(e)::value>(t, prim, x, y, pass, target);
    };
  };
  switch (pass.rules.edges) {
    case EdgeFunctions::Double:
      return body(variant(std::integral_constant<EdgeFunctions, EdgeFunctions::Double>{}));
    case EdgeFunctions::Float:
      return body(variant(std::integral_constant<EdgeFunctions, EdgeFunctions::Float>{}));
    case EdgeFunctions::Fixed4:
      return body(variant(std::integral_constant<EdgeFunctions, EdgeFunctions::Fixed4>{}));
    case EdgeFunctions::Fixed8:
      return body(variant(std::integral_constant<EdgeFunctions, EdgeFunctions::Fixed8>{}));
  }
}

// One pixel by the pass's body, chosen here (the cursor: one pixel a step).
inline ZTest draw_pixel(const ScreenTriangle& t, uint32_t prim, int x, int y, const PixelPass& pass,
                        const PixelTarget& target) {
  ZTest z;
  with_pixel_body(pass, [&](auto draw) { z = draw(t, prim, x, y, target); });
  return z;
}

// Per-pixel counts of a draw (RenderOptions::cost_map), one per pixel of the view: the pixel body's coverage
// tests and depth tests at each pixel (FrameBuffer::cost's EdgeTests and DepthTests maps).
struct PixelCostMaps {
  uint32_t* edge_tests;
  uint32_t* depth_tests;
};

// One draw of a list of triangles: the triangles, the view they are seen by, the threads, whether only depths
// are kept (shadow maps: no barycentrics), the rules (the default is the robust loop; the shadow maps keep it),
// which pixels each triangle visits, and where to count per pixel (null: nowhere).
struct DrawJob {
  const std::vector<RasterTriangle>& triangles;
  const CameraFrame& view;
  int threads = 1;
  bool depth_only = false;
  PixelRules rules = {};
  RasterTraversal traversal = RasterTraversal::Tiles;
  const PixelCostMaps* cost = nullptr;
  // rasterize() only: just the pixels of this rectangle are drawn and kept (the buffer holds only them); null:
  // the whole view.
  // A pixel's depth does not depend on which other pixels are drawn, so those it holds are the full draw's.
  const PixelRect* scissor = nullptr;
};

// The pixel loop over triangles [first, end) of `setup` (set up with the job's rules), into `vb`, by the job's
// traversal: binned into tiles (tiles in parallel), or every triangle over bands of rows (bands in parallel);
// counts set-up, culling and tests into `counters`. Per pixel the triangles come in their order, as one by one.
void draw_binned(const ScreenTriangles& setup, size_t first, const DrawJob& job, VisibilityBuffer& vb,
                 Counters& counters);

// Draws job.triangles as seen by job.view (near clip, tiles, top-left rule, z-buffer with ties to the lower
// primitive id). With `subset` (indices into the triangles, increasing), only those are drawn and the others
// count as culled. Same visibility buffer and counts as setup_triangles + draw_binned, in half their memory.
VisibilityBuffer rasterize(const DrawJob& job, Counters& counters, const std::vector<uint32_t>* subset = nullptr);

}  // namespace rastray::raster
