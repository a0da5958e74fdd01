// The fast raycaster: the naive raycaster's loop (raytrace_naive.cpp) with a BVH in place of the list of
// every primitive.
#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"
#include "raytrace/raytrace.h"

namespace rastray::raytrace {

FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  Bvh bvh(scene, options.threads);
  FrameBuffer frame(scene.camera.width, scene.camera.height, scene.background);
  FrameContext f(scene, options);
  trace_pixels(f, bvh, 0, size_t(f.width()) * size_t(f.height()), frame);
  return frame;
}

}  // namespace rastray::raytrace
