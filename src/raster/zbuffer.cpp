#include "raster/zbuffer.h"

#include <algorithm>

#include "common/util/parallel.h"
#include "raster/pixel_walk.h"

namespace rastray::raster {

VisibilityBuffer empty_visibility(int width, int height, bool depth_only, int threads, bool keyed) {
  return empty_visibility(PixelRect{0, 0, width - 1, height - 1}, depth_only, threads, keyed);
}

VisibilityBuffer empty_visibility(const PixelRect& r, bool depth_only, int threads, bool keyed) {
  VisibilityBuffer vb;
  vb.width = std::max(0, r.x1 - r.x0 + 1);
  vb.height = vb.width > 0 ? std::max(0, r.y1 - r.y0 + 1) : 0;
  vb.x0 = r.x0;
  vb.y0 = r.y0;
  const int width = vb.width, height = vb.height;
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
    for (size_t i = b; i < e; ++i)
      s.made[i] = uint8_t(setup_triangle(triangles[i], uint32_t(i), view, s.triangles[i].data(), rules));
  });
  return s;
}

namespace {

// The pixel body's view of a job: the exact decisions only where colours follow (not for depth-only maps).
PixelPass pixel_pass(const DrawJob& job) {
  return {job.triangles,  job.view.near_plane, job.view.far_plane,
          job.depth_only, job.rules,           job.depth_only ? nullptr : &job.view};
}

// The part of rectangle r in triangle t's box.
PixelRect intersect(const PixelRect& r, const ScreenTriangle& t) {
  return {std::max(r.x0, t.x0), std::max(r.y0, t.y0), std::min(r.x1, t.x1), std::min(r.y1, t.y1)};
}
PixelRect clip(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The `made` screen triangles' boxes cut to `area`; those with nothing left are dropped. Returns how many stay.
int clip_boxes(ScreenTriangle* made, int n, const PixelRect& area) {
  int kept = 0;
  for (int k = 0; k < n; ++k) {
    ScreenTriangle t = made[k];
    t.x0 = std::max(t.x0, area.x0);
    t.y0 = std::max(t.y0, area.y0);
    t.x1 = std::min(t.x1, area.x1);
    t.y1 = std::min(t.y1, area.y1);
    if (t.x0 <= t.x1 && t.y0 <= t.y1) made[kept++] = t;
  }
  return kept;
}

// How the tiled loop walks a triangle's box within a tile. Rejection needs the default double edge functions
// (its margin is their edge_bound); the variants walk the whole box.
enum class TileWalk { Box, Rejecting, Hierarchical };
TileWalk tile_walk(const DrawJob& job) {
  if (!job.rules.default_body()) return TileWalk::Box;
  return job.traversal == RasterTraversal::Hierarchical ? TileWalk::Hierarchical : TileWalk::Rejecting;
}

// One pixel by the body `draw`, and with cost maps its counts at the pixel: one coverage test, and a depth
// test when covered (as the body counts them into the counters).
template <class Draw>
inline void draw_counted(const Draw& draw, const ScreenTriangle& t, uint32_t prim, int x, int y,
                         const PixelTarget& target, const PixelCostMaps* cost) {
  const ZTest z = draw(t, prim, x, y, target);
  if (cost) {
    const size_t i = target.vb.index(x, y);  // the cost maps: the whole view's
    ++cost->edge_tests[i];
    cost->depth_tests[i] += z.covered;
  }
}

// Binning and the tiled pixel loop over screen triangles however they are stored, in chunks: chunks is how
// many, and for_each_in_chunk(c, f) calls f(made, screen) for every source triangle of chunk c in order,
// screen pointing at its `made` screen triangles. Chunk c's triangles all come before chunk c + 1's.
template <class ForEachInChunk>
void bin_and_draw(size_t chunks, ForEachInChunk for_each_in_chunk, const DrawJob& job, VisibilityBuffer& vb,
                  Counters& counters) {
  const std::vector<RasterTriangle>& triangles = job.triangles;
  const int tiles_x = (vb.width + kTileSize - 1) / kTileSize, tiles_y = (vb.height + kTileSize - 1) / kTileSize;
  const size_t tiles = size_t(tiles_x) * tiles_y;
  const int workers = resolve_threads(job.threads);
  // Tiles from the buffer's corner (the view's, or the scissor's); every triangle's box lies within it.
  auto for_each_tile = [&](const ScreenTriangle& t, auto f) {
    for (int ty = (t.y0 - vb.y0) / kTileSize; ty <= (t.y1 - vb.y0) / kTileSize; ++ty)
      for (int tx = (t.x0 - vb.x0) / kTileSize; tx <= (t.x1 - vb.x0) / kTileSize; ++tx) f(size_t(ty) * tiles_x + tx);
  };
  // Binning, in parallel over groups of consecutive chunks and still in scene order: each screen triangle
  // goes to every tile its bounding box touches. Pass 1 counts per group and tile; a prefix sum over tiles,
  // then over groups within a tile, gives each group its own stretch of each tile's list; pass 2 fills those
  // stretches. All lists share one array, allocated once at its size (a million small triangles: 8 MB).
  // Four groups a worker at most, so the counts stay small however many triangles and tiles there are.
  const size_t groups = std::min(chunks, size_t(4) * size_t(workers));
  auto for_each_in_group = [&](size_t g, auto f) {
    for (size_t c = g * chunks / groups; c < (g + 1) * chunks / groups; ++c) for_each_in_chunk(c, f);
  };
  std::vector<uint32_t> at(groups * tiles, 0);  // pass 1: group g's count in tile t; pass 2: where it writes
  std::vector<Counters> group_counts(groups);
  parallel_for(groups, 1, workers, [&](size_t b, size_t e, int) {
    for (size_t g = b; g < e; ++g) {
      uint32_t* count = &at[g * tiles];
      for_each_in_group(g, [&](int made, const ScreenTriangle* screen) {
        if (made == 0) ++group_counts[g].triangles_culled;
        group_counts[g].triangles_setup += made;
        for (int k = 0; k < made; ++k) for_each_tile(screen[k], [&](size_t tile) { ++count[tile]; });
      });
    }
  });
  for (const Counters& k : group_counts) counters += k;
  // Group by group (memory read in order): a count becomes where the group starts within the tile's list.
  std::vector<uint32_t> in_tile(tiles, 0);  // entries of the groups so far, per tile
  for (size_t g = 0; g < groups; ++g)
    for (size_t tile = 0; tile < tiles; ++tile) {
      const uint32_t n = at[g * tiles + tile];
      at[g * tiles + tile] = in_tile[tile];
      in_tile[tile] += n;
    }
  std::vector<size_t> tile_begin(tiles + 1, 0);  // tile t's list is binned[tile_begin[t], tile_begin[t + 1])
  for (size_t tile = 0; tile < tiles; ++tile) tile_begin[tile + 1] = tile_begin[tile] + in_tile[tile];
  std::vector<const ScreenTriangle*> binned(tile_begin[tiles]);
  parallel_for(groups, 1, workers, [&](size_t b, size_t e, int) {
    for (size_t g = b; g < e; ++g) {
      uint32_t* next = &at[g * tiles];
      for_each_in_group(g, [&](int made, const ScreenTriangle* screen) {
        for (int k = 0; k < made; ++k)
          for_each_tile(screen[k], [&](size_t tile) { binned[tile_begin[tile] + next[tile]++] = &screen[k]; });
      });
    }
  });

  // The pixel loop, tiles in parallel: for each triangle of the tile, the pixels of its box in the tile that
  // the walk visits. The body (default or a variant's) is chosen once here, so the default loop is the same
  // code as without variants.
  const PixelPass pass = pixel_pass(job);
  std::vector<Counters> per_worker(workers);
  auto draw_tiles = [&](auto draw, auto walk) {
    parallel_for(tiles, 1, workers, [&](size_t b, size_t e, int worker) {
      // Counts into a local, added once a tile: per-worker Counters side by side share a cache line, and
      // bumping them per pixel from two threads would make the line bounce between the cores.
      Counters k;
      const PixelTarget target{vb, k};
      for (size_t tile = b; tile < e; ++tile) {
        int tx0 = vb.x0 + int(tile % tiles_x) * kTileSize, ty0 = vb.y0 + int(tile / tiles_x) * kTileSize;
        int tx1 = std::min(tx0 + kTileSize, vb.x0 + vb.width) - 1,
            ty1 = std::min(ty0 + kTileSize, vb.y0 + vb.height) - 1;
        for (size_t j = tile_begin[tile]; j < tile_begin[tile + 1]; ++j) {
          const ScreenTriangle& t = *binned[j];
          const uint32_t prim = triangles[t.source].prim;
          walk(t, intersect({tx0, ty0, tx1, ty1}, t), k,
               [&](int x, int y) { draw_counted(draw, t, prim, x, y, target, job.cost); });
        }
      }
      per_worker[worker] += k;
    });
  };
  // One instance of the loop for each walk: chosen once, as the body.
  with_pixel_body(pass, [&](auto draw) {
    switch (tile_walk(job)) {
      case TileWalk::Box:
        return draw_tiles(
            draw, [](const ScreenTriangle&, const PixelRect& r, Counters&, auto visit) { walk_rect(r, visit); });
      case TileWalk::Rejecting:
        return draw_tiles(draw, [](const ScreenTriangle& t, const PixelRect& r, Counters& k, auto visit) {
          walk_rect_rejecting(t, r, k, visit);
        });
      case TileWalk::Hierarchical:
        return draw_tiles(draw, [](const ScreenTriangle& t, const PixelRect& r, Counters& k, auto visit) {
          walk_hierarchical(t, r, k, visit);
        });
    }
  });
  for (const Counters& k : per_worker) counters += k;
}

// The untiled traversals (screen, bbox): the rows in bands, in parallel; each band runs every screen triangle
// in order over the band's row of the screen, or over the band's rows of the triangle's box. Chunks as above.
template <class ForEachInChunk>
void draw_in_bands(size_t chunks, ForEachInChunk for_each_in_chunk, const DrawJob& job, VisibilityBuffer& vb,
                   Counters& counters) {
  for (size_t c = 0; c < chunks; ++c)
    for_each_in_chunk(c, [&](int made, const ScreenTriangle*) {
      if (made == 0) ++counters.triangles_culled;
      counters.triangles_setup += made;
    });
  const bool whole_screen = job.traversal == RasterTraversal::Screen;
  const int workers = resolve_threads(job.threads);
  const size_t band = std::max<size_t>(1, (size_t(vb.height) + 4 * workers - 1) / (4 * workers));  // 4 a worker
  const PixelPass pass = pixel_pass(job);
  std::vector<Counters> per_worker(workers);
  with_pixel_body(pass, [&](auto draw) {
    parallel_for(size_t(vb.height), band, workers, [&](size_t y0, size_t y1, int worker) {
      Counters k;  // added once a band (see the tiled loop)
      const PixelTarget target{vb, k};
      const PixelRect rows{vb.x0, vb.y0 + int(y0), vb.x0 + vb.width - 1, vb.y0 + int(y1) - 1};
      for (size_t c = 0; c < chunks; ++c)
        for_each_in_chunk(c, [&](int made, const ScreenTriangle* screen) {
          for (int m = 0; m < made; ++m) {
            const ScreenTriangle& t = screen[m];
            const uint32_t prim = job.triangles[t.source].prim;
            walk_rect(whole_screen ? rows : intersect(rows, t),
                      [&](int x, int y) { draw_counted(draw, t, prim, x, y, target, job.cost); });
          }
        });
      per_worker[worker] += k;
    });
  });
  for (const Counters& k : per_worker) counters += k;
}

// The job's traversal: binned into tiles, or bands of rows.
template <class ForEachInChunk>
void draw_triangles(size_t chunks, ForEachInChunk for_each_in_chunk, const DrawJob& job, VisibilityBuffer& vb,
                    Counters& counters) {
  if (job.traversal == RasterTraversal::Screen || job.traversal == RasterTraversal::BBox)
    draw_in_bands(chunks, for_each_in_chunk, job, vb, counters);
  else
    bin_and_draw(chunks, for_each_in_chunk, job, vb, counters);
}

// render()'s set-up, compact: a run of consecutive triangles keeps only the screen triangles they made (one
// each but when the near plane cuts a corner off), not the two slots of ScreenTriangles. For a mesh of a
// million triangles that is 144 MB instead of 288.
struct SetupRun {
  std::vector<ScreenTriangle> screen;  // in the triangles' order
  std::vector<uint8_t> made;  // per triangle of the run
};
constexpr size_t kSetupRun = 4096;
constexpr size_t kBatchRuns = 32;  // 131 072 triangles a batch

}  // namespace

void draw_binned(const ScreenTriangles& setup, size_t first, const DrawJob& job, VisibilityBuffer& vb,
                 Counters& counters) {
  const std::vector<RasterTriangle>& triangles = job.triangles;
  const size_t count = triangles.size() - first, chunks = (count + kSetupRun - 1) / kSetupRun;
  auto each = [&](size_t c, auto f) {
    const size_t begin = first + c * kSetupRun, end = std::min(triangles.size(), begin + kSetupRun);
    for (size_t i = begin; i < end; ++i) f(int(setup.made[i]), setup.triangles[i].data());
  };
  draw_triangles(chunks, each, job, vb, counters);
}

VisibilityBuffer rasterize(const DrawJob& job, Counters& counters, const std::vector<uint32_t>* subset) {
  const std::vector<RasterTriangle>& triangles = job.triangles;
  const CameraFrame& view = job.view;
  const PixelRules& rules = job.rules;
  const PixelRect whole{0, 0, view.width - 1, view.height - 1};
  const PixelRect area = job.scissor ? clip(*job.scissor, whole) : whole;
  VisibilityBuffer vb = empty_visibility(area, job.depth_only, job.threads, rules.keyed());
  // Set-up in parallel over runs of triangles (the subset's, when given); the others count as culled.
  const size_t count = subset ? subset->size() : triangles.size();
  counters.triangles_culled += triangles.size() - count;
  // In batches of consecutive runs, each set up, binned and drawn before the next: a pixel still meets the
  // triangles in scene order, so the buffer is the same bit for bit, but only one batch's screen triangles
  // are held at a time (a million-triangle mesh: 20 MB instead of 152; docs/performance.md weighs the cost).
  const size_t all_runs = (count + kSetupRun - 1) / kSetupRun;
  for (size_t first_run = 0; first_run < all_runs; first_run += kBatchRuns) {
    std::vector<SetupRun> runs(std::min(kBatchRuns, all_runs - first_run));
    parallel_for(runs.size(), 1, resolve_threads(job.threads), [&](size_t b, size_t e, int) {
      for (size_t r = b; r < e; ++r) {
        const size_t begin = (first_run + r) * kSetupRun, end = std::min(count, begin + kSetupRun);
        SetupRun& run = runs[r];
        run.screen.reserve(end - begin);
        run.made.resize(end - begin);
        for (size_t j = begin; j < end; ++j) {
          const uint32_t i = subset ? (*subset)[j] : uint32_t(j);
          ScreenTriangle made[2];
          int n = setup_triangle(triangles[i], i, view, made, rules);
          if (job.scissor) n = clip_boxes(made, n, area);
          run.made[j - begin] = uint8_t(n);
          run.screen.insert(run.screen.end(), made, made + n);
        }
      }
    });
    auto each = [&](size_t r, auto f) {
      const ScreenTriangle* screen = runs[r].screen.data();
      for (uint8_t n : runs[r].made) {
        f(int(n), screen);
        screen += n;
      }
    };
    draw_triangles(runs.size(), each, job, vb, counters);
  }
  return vb;
}

}  // namespace rastray::raster
