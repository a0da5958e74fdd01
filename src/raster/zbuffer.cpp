#include "raster/zbuffer.h"

#include <algorithm>

#include "common/parallel.h"

namespace rastray::raster {

VisibilityBuffer empty_visibility(int width, int height, bool depth_only, int threads, bool keyed) {
  VisibilityBuffer vb;
  vb.width = width;
  vb.height = height;
  const size_t pixels = size_t(width) * height;
  vb.depth.resize(pixels);
  vb.source.resize(pixels);
  if (!depth_only) vb.bary.resize(pixels);
  if (keyed) vb.key.resize(pixels);
  // Cleared by rows of 64 k pixels on every thread: the clear is most of a small scene's frame.
  parallel_for(pixels, 65536, resolve_threads(threads), [&](size_t b, size_t e, int) {
    std::fill(vb.depth.begin() + b, vb.depth.begin() + e, std::numeric_limits<double>::infinity());
    std::fill(vb.source.begin() + b, vb.source.begin() + e, kNoPrim);
    if (!depth_only) std::fill(vb.bary.begin() + b, vb.bary.begin() + e, glm::dvec2(0));
    if (keyed) std::fill(vb.key.begin() + b, vb.key.begin() + e, std::numeric_limits<float>::infinity());
  });
  return vb;
}

ScreenTriangles setup_triangles(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                                const PixelRules& rules) {
  ScreenTriangles s;
  s.triangles.resize(triangles.size());
  s.made.resize(triangles.size());
  // Each triangle keeps its slot, so the order stays the scene's.
  parallel_for(triangles.size(), 4096, resolve_threads(threads), [&](size_t b, size_t e, int) {
    for (size_t i = b; i < e; ++i) s.made[i] = uint8_t(setup_triangle(triangles[i], uint32_t(i), view, s.triangles[i].data(), rules));
  });
  return s;
}

namespace {

// Binning and the tiled pixel loop over screen triangles however they are stored: for_each_triangle(f) calls
// f(made, screen) for every source triangle in order, screen pointing at its `made` screen triangles.
template <class ForEachTriangle>
void bin_and_draw(ForEachTriangle for_each_triangle, const std::vector<RasterTriangle>& triangles,
                  const CameraFrame& view, int threads, bool depth_only, const PixelRules& rules, VisibilityBuffer& vb,
                  Counters& counters) {
  // Binning: each screen triangle goes to every tile its bounding box touches, in scene order. A first pass
  // counts, so each tile's list is allocated once at its size (a million small triangles: 8 MB, not twice).
  const int tiles_x = (vb.width + kTileSize - 1) / kTileSize, tiles_y = (vb.height + kTileSize - 1) / kTileSize;
  std::vector<std::vector<const ScreenTriangle*>> bins(size_t(tiles_x) * tiles_y);
  auto for_each_tile = [&](const ScreenTriangle& t, auto f) {
    for (int ty = t.y0 / kTileSize; ty <= t.y1 / kTileSize; ++ty)
      for (int tx = t.x0 / kTileSize; tx <= t.x1 / kTileSize; ++tx) f(size_t(ty) * tiles_x + tx);
  };
  std::vector<uint32_t> per_tile(bins.size(), 0);
  for_each_triangle([&](int made, const ScreenTriangle* screen) {
    for (int k = 0; k < made; ++k) for_each_tile(screen[k], [&](size_t tile) { ++per_tile[tile]; });
  });
  for (size_t tile = 0; tile < bins.size(); ++tile) bins[tile].reserve(per_tile[tile]);
  for_each_triangle([&](int made, const ScreenTriangle* screen) {
    if (made == 0) ++counters.triangles_culled;
    for (int k = 0; k < made; ++k) {
      ++counters.triangles_setup;
      for_each_tile(screen[k], [&](size_t tile) { bins[tile].push_back(&screen[k]); });
    }
  });

  // The pixel loop, tiles in parallel: for each triangle of the tile, for each pixel of its box. The body
  // (default or a variant's) is chosen once here, so the default loop is the same code as without variants.
  const PixelPass pass{triangles, view.near_plane, view.far_plane, depth_only, rules};
  const int workers = resolve_threads(threads);
  std::vector<Counters> per_worker(workers);
  with_pixel_body(pass, [&](auto draw) {
    parallel_for(bins.size(), 1, workers, [&](size_t b, size_t e, int worker) {
      // Counts into a local, added once a tile: per-worker Counters side by side share a cache line, and
      // bumping them per pixel from two threads would make the line bounce between the cores.
      Counters k;
      for (size_t tile = b; tile < e; ++tile) {
        int tx0 = int(tile % tiles_x) * kTileSize, ty0 = int(tile / tiles_x) * kTileSize;
        int tx1 = std::min(tx0 + kTileSize, vb.width) - 1, ty1 = std::min(ty0 + kTileSize, vb.height) - 1;
        for (const ScreenTriangle* t : bins[tile]) {
          const uint32_t prim = triangles[t->source].prim;
          for (int y = std::max(ty0, t->y0); y <= std::min(ty1, t->y1); ++y)
            for (int x = std::max(tx0, t->x0); x <= std::min(tx1, t->x1); ++x) draw(*t, prim, x, y, vb, k);
        }
      }
      per_worker[worker] += k;
    });
  });
  for (const Counters& k : per_worker) counters += k;
}

// render()'s set-up, compact: a run of consecutive triangles keeps only the screen triangles they made (one
// each but when the near plane cuts a corner off), not the two slots of ScreenTriangles. For a mesh of a
// million triangles that is 144 MB instead of 288.
struct SetupRun {
  std::vector<ScreenTriangle> screen;  // in the triangles' order
  std::vector<uint8_t> made;           // per triangle of the run
};
constexpr size_t kSetupRun = 4096;

}  // namespace

void draw_binned(const ScreenTriangles& setup, size_t first, const std::vector<RasterTriangle>& triangles,
                 const CameraFrame& view, int threads, bool depth_only, VisibilityBuffer& vb, Counters& counters,
                 const PixelRules& rules) {
  auto each = [&](auto f) {
    for (size_t i = first; i < triangles.size(); ++i) f(int(setup.made[i]), setup.triangles[i].data());
  };
  bin_and_draw(each, triangles, view, threads, depth_only, rules, vb, counters);
}

VisibilityBuffer rasterize(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                           bool depth_only, Counters& counters, const std::vector<uint32_t>* subset,
                           const PixelRules& rules) {
  VisibilityBuffer vb = empty_visibility(view.width, view.height, depth_only, threads, rules.keyed());
  // Set-up in parallel over runs of triangles (the subset's, when given); the others count as culled.
  const size_t count = subset ? subset->size() : triangles.size();
  counters.triangles_culled += triangles.size() - count;
  std::vector<SetupRun> runs((count + kSetupRun - 1) / kSetupRun);
  parallel_for(runs.size(), 1, resolve_threads(threads), [&](size_t b, size_t e, int) {
    for (size_t r = b; r < e; ++r) {
      const size_t begin = r * kSetupRun, end = std::min(count, begin + kSetupRun);
      SetupRun& run = runs[r];
      run.screen.reserve(end - begin);
      run.made.resize(end - begin);
      for (size_t j = begin; j < end; ++j) {
        const uint32_t i = subset ? (*subset)[j] : uint32_t(j);
        ScreenTriangle made[2];
        int n = setup_triangle(triangles[i], i, view, made, rules);
        run.made[j - begin] = uint8_t(n);
        run.screen.insert(run.screen.end(), made, made + n);
      }
    }
  });
  auto each = [&](auto f) {
    for (const SetupRun& run : runs) {
      const ScreenTriangle* screen = run.screen.data();
      for (uint8_t n : run.made) {
        f(int(n), screen);
        screen += n;
      }
    }
  };
  bin_and_draw(each, triangles, view, threads, depth_only, rules, vb, counters);
  return vb;
}

}  // namespace rastray::raster
