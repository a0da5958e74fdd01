// The naive rasterizer: the naive raycaster's two loops in the other order.
#include "common/camera.h"
#include "common/parallel.h"
#include "raster/naive_loop.h"
#include "raster/raster.h"

namespace rastray::raster {

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  const Camera& c = scene.camera;
  CameraFrame cam(c);
  geometry::RayTriangleTest test{options.ray_triangle, options.precision};
  FrameBuffer frame(c.width, c.height, scene.background);
  HitBuffer best(size_t(c.width) * c.height);
  int workers = resolve_threads(options.threads);
  std::vector<Counters> counters(workers);
  const uint32_t prims = uint32_t(scene.primitive_count());
  // Each worker owns a band of rows and runs the whole loop order on it: for each primitive, each pixel.
  size_t band = (size_t(c.height) + workers - 1) / workers;
  parallel_for(size_t(c.height), band, workers, [&](size_t y0, size_t y1, int worker) {
    for (uint32_t p = 0; p < prims; ++p)
      for (size_t y = y0; y < y1; ++y)
        for (int x = 0; x < c.width; ++x)
          test_pixel(scene, test, cam, p, x, int(y), best[size_t(y) * c.width + x], counters[worker]);
  });
  for (const Counters& k : counters) frame.counters += k;
  finish_naive(scene, options, best, frame);
  return frame;
}

}  // namespace rastray::raster
