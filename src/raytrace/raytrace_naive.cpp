// The naive raycaster, as the lecture writes it:
//
//   for each pixel                                  trace_pixels (pixel_loop.h), rows in parallel
//     for each primitive: keep the closest hit      AllPrimitives::closest (all_primitives.h)
//     shadow rays to each light, shade              shade_hit (pixel_loop.h)
//
// The naive rasterizer (raster/raster_naive.cpp) runs the same ray test with the two loops swapped.
#include "raytrace/all_primitives.h"
#include "raytrace/pixel_loop.h"
#include "raytrace/raytrace.h"

namespace rastray::raytrace {

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  FrameBuffer frame(scene.camera.width, scene.camera.height, scene.background);
  FrameContext f(scene, options);
  start_ray_cost(options, frame);
  trace_pixels(f, naive_primitives(f), 0, size_t(f.width()) * size_t(f.height()), frame);
  return frame;
}

namespace {

// The same loop a few rows at a time (the viewer's progressive panel): the finished frame is render_naive's.
class NaiveRows : public ProgressiveRows {
 public:
  NaiveRows(const Scene& scene, const RenderOptions& options)
      : f_(scene, options), frame_(scene.camera.width, scene.camera.height, scene.background) {
    start_ray_cost(options, frame_);
  }

  void render_rows(int y0, int y1) override {
    const size_t width = size_t(f_.width());
    trace_pixels(f_, naive_primitives(f_), size_t(y0) * width, size_t(y1) * width, frame_);
  }
  void finish() override {}
  const FrameBuffer& frame() const override { return frame_; }
  int rows_per_chunk() const override { return resolve_threads(f_.options.threads); }

 private:
  FrameContext f_;
  FrameBuffer frame_;
};

}  // namespace

std::unique_ptr<ProgressiveRows> make_naive_rows(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<NaiveRows>(scene, options);
}

}  // namespace rastray::raytrace
