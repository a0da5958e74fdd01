// The naive rasterizer: the naive raycaster's two loops in the other order.
#include "raster/naive_loop.h"
#include "raster/raster.h"

namespace rastray::raster {

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  FrameBuffer frame(scene.camera.width, scene.camera.height, scene.background);
  HitBuffer best(size_t(scene.camera.width) * scene.camera.height);
  naive_visibility(scene, options, 0, best, frame.counters);  // for each primitive, for each pixel
  finish_naive(scene, options, best, frame);                  // shadows (loops swapped too), shading
  return frame;
}

}  // namespace rastray::raster
