#include "raster/zbuffer.h"

#include <algorithm>
#include <limits>

#include "common/parallel.h"

namespace rastray::raster {

namespace {
constexpr int kTile = 32;  // tile side in pixels: a tile's depths stay in cache while its triangles run
}

VisibilityBuffer rasterize(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                           bool depth_only, Counters& counters) {
  VisibilityBuffer vb;
  vb.width = view.width;
  vb.height = view.height;
  const size_t pixels = size_t(vb.width) * vb.height;
  vb.depth.assign(pixels, std::numeric_limits<double>::infinity());
  vb.source.assign(pixels, kNoPrim);
  if (!depth_only) vb.bary.assign(pixels, glm::dvec2(0));

  // 1. Set-up, in parallel over triangles; each keeps its slot so the order stays the scene's.
  const int workers = resolve_threads(threads);
  std::vector<std::array<ScreenTriangle, 2>> setup(triangles.size());
  std::vector<uint8_t> made(triangles.size());
  parallel_for(triangles.size(), 4096, workers, [&](size_t b, size_t e, int) {
    for (size_t i = b; i < e; ++i) made[i] = uint8_t(setup_triangle(triangles[i], uint32_t(i), view, setup[i].data()));
  });

  // 2. Binning: each screen triangle goes to every tile its bounding box touches, in scene order.
  const int tiles_x = (vb.width + kTile - 1) / kTile, tiles_y = (vb.height + kTile - 1) / kTile;
  std::vector<std::vector<const ScreenTriangle*>> bins(size_t(tiles_x) * tiles_y);
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (made[i] == 0) ++counters.triangles_culled;
    for (int k = 0; k < made[i]; ++k) {
      const ScreenTriangle& t = setup[i][k];
      ++counters.triangles_setup;
      for (int ty = t.y0 / kTile; ty <= t.y1 / kTile; ++ty)
        for (int tx = t.x0 / kTile; tx <= t.x1 / kTile; ++tx) bins[size_t(ty) * tiles_x + tx].push_back(&t);
    }
  }

  // 3. The pixel loop, tiles in parallel: for each triangle of the tile, for each pixel of its box.
  const double far_plane = view.far_plane;
  std::vector<Counters> per_worker(workers);
  parallel_for(bins.size(), 1, workers, [&](size_t b, size_t e, int worker) {
    Counters& k = per_worker[worker];
    for (size_t tile = b; tile < e; ++tile) {
      int tx0 = int(tile % tiles_x) * kTile, ty0 = int(tile / tiles_x) * kTile;
      int tx1 = std::min(tx0 + kTile, vb.width) - 1, ty1 = std::min(ty0 + kTile, vb.height) - 1;
      for (const ScreenTriangle* t : bins[tile]) {
        const uint32_t prim = triangles[t->source].prim;
        for (int y = std::max(ty0, t->y0); y <= std::min(ty1, t->y1); ++y) {
          for (int x = std::max(tx0, t->x0); x <= std::min(tx1, t->x1); ++x) {
            ++k.intersection_tests;
            Coverage c = coverage(*t, {x + 0.5, y + 0.5});
            if (!c.inside) continue;
            Interpolated v = interpolate(*t, c);
            size_t i = size_t(y) * vb.width + x;
            // Depth test: closer wins; an equal depth goes to the lower primitive id, as in the raycaster.
            uint32_t current = vb.source[i] == kNoPrim ? kNoPrim : triangles[vb.source[i]].prim;
            bool pass = v.depth < far_plane && (v.depth < vb.depth[i] || (v.depth == vb.depth[i] && prim < current));
            if (!pass) {
              ++k.depth_tests_failed;
              continue;
            }
            ++k.depth_tests_passed;
            vb.depth[i] = v.depth;
            vb.source[i] = t->source;
            if (!depth_only) vb.bary[i] = v.bary;
          }
        }
      }
    }
  });
  for (const Counters& k : per_worker) counters += k;
  return vb;
}

}  // namespace rastray::raster
