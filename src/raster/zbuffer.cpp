#include "raster/zbuffer.h"

#include <algorithm>

#include "common/parallel.h"

namespace rastray::raster {

VisibilityBuffer empty_visibility(int width, int height, bool depth_only) {
  VisibilityBuffer vb;
  vb.width = width;
  vb.height = height;
  const size_t pixels = size_t(width) * height;
  vb.depth.assign(pixels, std::numeric_limits<double>::infinity());
  vb.source.assign(pixels, kNoPrim);
  if (!depth_only) vb.bary.assign(pixels, glm::dvec2(0));
  return vb;
}

ScreenTriangles setup_triangles(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads) {
  ScreenTriangles s;
  s.triangles.resize(triangles.size());
  s.made.resize(triangles.size());
  // Each triangle keeps its slot, so the order stays the scene's.
  parallel_for(triangles.size(), 4096, resolve_threads(threads), [&](size_t b, size_t e, int) {
    for (size_t i = b; i < e; ++i) s.made[i] = uint8_t(setup_triangle(triangles[i], uint32_t(i), view, s.triangles[i].data()));
  });
  return s;
}

void draw_binned(const ScreenTriangles& setup, size_t first, const std::vector<RasterTriangle>& triangles,
                 const CameraFrame& view, int threads, bool depth_only, VisibilityBuffer& vb, Counters& counters) {
  // Binning: each screen triangle goes to every tile its bounding box touches, in scene order.
  const int tiles_x = (vb.width + kTileSize - 1) / kTileSize, tiles_y = (vb.height + kTileSize - 1) / kTileSize;
  std::vector<std::vector<const ScreenTriangle*>> bins(size_t(tiles_x) * tiles_y);
  for (size_t i = first; i < triangles.size(); ++i) {
    if (setup.made[i] == 0) ++counters.triangles_culled;
    for (int k = 0; k < setup.made[i]; ++k) {
      const ScreenTriangle& t = setup.triangles[i][k];
      ++counters.triangles_setup;
      for (int ty = t.y0 / kTileSize; ty <= t.y1 / kTileSize; ++ty)
        for (int tx = t.x0 / kTileSize; tx <= t.x1 / kTileSize; ++tx) bins[size_t(ty) * tiles_x + tx].push_back(&t);
    }
  }

  // The pixel loop, tiles in parallel: for each triangle of the tile, for each pixel of its box.
  const double far_plane = view.far_plane;
  const int workers = resolve_threads(threads);
  std::vector<Counters> per_worker(workers);
  parallel_for(bins.size(), 1, workers, [&](size_t b, size_t e, int worker) {
    Counters& k = per_worker[worker];
    for (size_t tile = b; tile < e; ++tile) {
      int tx0 = int(tile % tiles_x) * kTileSize, ty0 = int(tile / tiles_x) * kTileSize;
      int tx1 = std::min(tx0 + kTileSize, vb.width) - 1, ty1 = std::min(ty0 + kTileSize, vb.height) - 1;
      for (const ScreenTriangle* t : bins[tile]) {
        const uint32_t prim = triangles[t->source].prim;
        for (int y = std::max(ty0, t->y0); y <= std::min(ty1, t->y1); ++y)
          for (int x = std::max(tx0, t->x0); x <= std::min(tx1, t->x1); ++x)
            draw_pixel(*t, prim, x, y, triangles, far_plane, depth_only, vb, k);
      }
    }
  });
  for (const Counters& k : per_worker) counters += k;
}

VisibilityBuffer rasterize(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                           bool depth_only, Counters& counters) {
  VisibilityBuffer vb = empty_visibility(view.width, view.height, depth_only);
  ScreenTriangles setup = setup_triangles(triangles, view, threads);  // in parallel over triangles
  draw_binned(setup, 0, triangles, view, threads, depth_only, vb, counters);
  return vb;
}

}  // namespace rastray::raster
