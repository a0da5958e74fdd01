// The naive rasterizer a few rows at a time (the viewer's progressive panel): render_naive's loop on bands of
// one row, calling the same loop body, so the finished frame is render_naive's bit for bit. Rows are shown
// with every light reaching them until finish(), which runs the shadow pass and shades every pixel again.
#include "raster/raster.h"

#include "common/util/parallel.h"
#include "raster/naive_loop.h"

namespace rastray::raster {

namespace {

class NaiveRows : public ProgressiveRows {
 public:
  NaiveRows(const Scene& scene, const RenderOptions& options)
      : scene_(scene), options_(options), cam_(scene.camera), workers_(resolve_threads(options.threads)),
        frame_(scene.camera.width, scene.camera.height, scene.background),
        best_(size_t(frame_.width) * frame_.height), all_lit_(scene.lights.size(), 1.0f) {}

  void render_rows(int y0, int y1) override {
    std::vector<Counters> counters(static_cast<size_t>(workers_));
    const int width = frame_.width;
    geometry::RayTriangleTest test{options_.ray_triangle, options_.precision};
    const uint32_t prims = uint32_t(scene_.primitive_count());
    parallel_for(size_t(y1 - y0), 1, workers_, [&](size_t r0, size_t r1, int worker) {
      for (size_t r = r0; r < r1; ++r) {
        const int y = y0 + int(r);
        for (uint32_t p = 0; p < prims; ++p)  // for each primitive, each pixel of the row
          for (int x = 0; x < width; ++x)
            test_pixel(scene_, test, cam_, p, x, y, best_[size_t(y) * width + x], counters[size_t(worker)]);
        for (int x = 0; x < width; ++x) preview(x, y);
      }
    });
    for (const Counters& k : counters) frame_.counters += k;
  }

  void finish() override { finish_naive(scene_, options_, best_, frame_); }
  const FrameBuffer& frame() const override { return frame_; }
  int rows_per_chunk() const override { return workers_; }

 private:
  // A preview of the pixel: every light reaching it (the shadow pass comes after the loop).
  void preview(int x, int y) {
    size_t i = size_t(y) * frame_.width + x;
    if (!best_[i]) return;
    SurfaceHit surface = surface_at(scene_, *best_[i], camera_ray(cam_, x, y), cam_);
    write_pixel(scene_, cam_, options_.texture_filter, *best_[i], surface, all_lit_, i, frame_);
  }

  const Scene& scene_;
  RenderOptions options_;
  CameraFrame cam_;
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
