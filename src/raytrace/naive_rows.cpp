// The naive raycaster a few rows at a time (the viewer's progressive panel): render_naive's loop on bands of
// one row, calling the same loop body (pixel_loop.h), so the finished frame is render_naive's bit for bit.
#include "raytrace/raytrace.h"

#include "common/util/parallel.h"
#include "raytrace/pixel_loop.h"

namespace rastray::raytrace {

namespace {

class NaiveRows : public ProgressiveRows {
 public:
  NaiveRows(const Scene& scene, const RenderOptions& options)
      : scene_(scene), options_(options), cam_(scene.camera), features_(scene.features()),
        workers_(resolve_threads(options.threads)), frame_(scene.camera.width, scene.camera.height, scene.background) {}

  void render_rows(int y0, int y1) override {
    std::vector<Counters> counters(static_cast<size_t>(workers_));
    AllPrimitives every{scene_};
    parallel_for(size_t(y1 - y0), 1, workers_, [&](size_t r0, size_t r1, int worker) {
      std::vector<float> visible(scene_.lights.size());
      for (size_t r = r0; r < r1; ++r)  // for each pixel of the row, every primitive
        for (int x = 0; x < frame_.width; ++x)
          trace_pixel(scene_, features_, cam_, every, options_, x, y0 + int(r), frame_, counters[size_t(worker)],
                      visible);
    });
    for (const Counters& k : counters) frame_.counters += k;
  }

  void finish() override {}
  const FrameBuffer& frame() const override { return frame_; }
  int rows_per_chunk() const override { return workers_; }

 private:
  const Scene& scene_;
  RenderOptions options_;
  CameraFrame cam_;
  Features features_;
  int workers_;
  FrameBuffer frame_;
};

}  // namespace

std::unique_ptr<ProgressiveRows> make_naive_rows(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<NaiveRows>(scene, options);
}

}  // namespace rastray::raytrace
