#include "raytrace/raytrace.h"

#include "common/parallel.h"
#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"

namespace rastray::raytrace {

namespace {

// For each pixel (rows in parallel), the loop body of pixel_loop.h.
template <class Accel>
FrameBuffer render_pixels(const Scene& scene, const RenderOptions& options, const Accel& accel) {
  const Camera& c = scene.camera;
  CameraFrame cam(c);
  Features features = scene.features();
  FrameBuffer frame(c.width, c.height, scene.background);
  int workers = resolve_threads(options.threads);
  std::vector<Counters> counters(workers);
  parallel_for(size_t(c.height), 1, workers, [&](size_t y0, size_t y1, int worker) {
    std::vector<float> visible(scene.lights.size());
    for (size_t y = y0; y < y1; ++y)
      for (int x = 0; x < c.width; ++x)
        trace_pixel(scene, features, cam, accel, options, x, int(y), frame, counters[worker], visible);
  });
  for (const Counters& k : counters) frame.counters += k;
  return frame;
}

}  // namespace

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  return render_pixels(scene, options, AllPrimitives{scene});
}

FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  Bvh bvh(scene, options.threads);
  return render_pixels(scene, options, bvh);
}

}  // namespace rastray::raytrace
