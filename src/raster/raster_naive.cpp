// The naive rasterizer, as the lecture writes it -- the naive raycaster (raytrace/raytrace_naive.cpp) with
// its two loops swapped:
//
//   for each primitive                                        naive_visibility_rows, below
//     for each pixel: the ray test, keep the closer hit       test_pixel (naive_loop.h)
//   for each light, each primitive, each pixel: shadows      finish_naive (naive_loop.cpp)
//   shade every covered pixel
#include "common/util/parallel.h"
#include "raster/naive_loop.h"
#include "raster/raster.h"

namespace rastray::raster {

void naive_visibility_rows(const FrameContext& f, int y0, int y1, uint32_t first, HitBuffer& best, Counters& k,
                           uint32_t* primary_tests) {
  for (uint32_t p = first; p < f.primitives(); ++p)
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < f.width(); ++x) {
        test_pixel(f, p, x, y, best[f.index(x, y)], k);
        if (primary_tests) ++primary_tests[f.index(x, y)];
      }
}

void naive_visibility(const FrameContext& f, uint32_t first, HitBuffer& best, Counters& counters,
                      uint32_t* primary_tests) {
  int workers = resolve_threads(f.options.threads);
  std::vector<Counters> per_worker(workers);
  size_t band = (size_t(f.height()) + workers - 1) / workers;  // one band of rows per worker
  parallel_for(size_t(f.height()), band, workers, [&](size_t y0, size_t y1, int worker) {
    naive_visibility_rows(f, int(y0), int(y1), first, best, per_worker[worker], primary_tests);
  });
  for (const Counters& k : per_worker) counters += k;
}

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  FrameContext f(scene, options);
  FrameBuffer frame(f.width(), f.height(), scene.background);
  HitBuffer best(size_t(f.width()) * f.height());
  // Cost maps: every ray test of this loop is at a pixel, the camera ray's or its point's shadow ray.
  uint32_t* primary_tests = options.cost_map ? frame.cost.start(CostKind::PrimaryTests).data() : nullptr;
  uint32_t* shadow_tests = options.cost_map ? frame.cost.start(CostKind::ShadowTests).data() : nullptr;
  naive_visibility(f, 0, best, frame.counters, primary_tests);  // for each primitive, for each pixel
  finish_naive(f, best, frame, shadow_tests);  // shadows (loops swapped too), shading
  if (options.cost_map) {
    frame.cost.elsewhere = frame.counters;  // the depth tests, shadow rays, ...: no map holds them
    frame.cost.elsewhere.intersection_tests = 0;  // all in the two maps
  }
  return frame;
}

namespace {

// The same loop a few rows at a time (the viewer's progressive panel), on bands of one row; rows are shown
// with every light reaching them until finish(), which runs the shadow pass and shades every pixel again.
class NaiveRows : public ProgressiveRows {
 public:
  NaiveRows(const Scene& scene, const RenderOptions& options)
      : f_(scene, options),
        workers_(resolve_threads(options.threads)),
        frame_(f_.width(), f_.height(), scene.background),
        best_(size_t(f_.width()) * f_.height()),
        all_lit_(scene.lights.size(), 1.0f) {}

  void render_rows(int y0, int y1) override {
    std::vector<Counters> counters(static_cast<size_t>(workers_));
    parallel_for(size_t(y1 - y0), 1, workers_, [&](size_t r0, size_t r1, int worker) {
      for (int y = y0 + int(r0); y < y0 + int(r1); ++y) {
        naive_visibility_rows(f_, y, y + 1, 0, best_, counters[size_t(worker)]);
        for (int x = 0; x < f_.width(); ++x) preview(x, y);
      }
    });
    for (const Counters& k : counters) frame_.counters += k;
  }

  void finish() override { finish_naive(f_, best_, frame_); }
  const FrameBuffer& frame() const override { return frame_; }
  int rows_per_chunk() const override { return workers_; }

 private:
  // A preview of the pixel: every light reaching it (the shadow pass comes after the loop).
  void preview(int x, int y) {
    size_t i = f_.index(x, y);
    if (!best_[i]) return;
    SurfaceHit surface = surface_at(f_.scene, *best_[i], camera_ray(f_.cam, x, y), f_.cam);
    write_pixel(f_, *best_[i], surface, all_lit_, i, frame_);
  }

  FrameContext f_;
  int workers_;
  FrameBuffer frame_;
  HitBuffer best_;  // the naive rasterizer's z-buffer, in ray parameter t
  std::vector<float> all_lit_;
};

}  // namespace

std::unique_ptr<ProgressiveRows> make_naive_rows(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<NaiveRows>(scene, options);
}

}  // namespace rastray::raster
