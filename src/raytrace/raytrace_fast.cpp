// The fast raycaster: the naive raycaster's loop (raytrace_naive.cpp) with an acceleration structure in place
// of the list of every primitive: the binned-SAH BVH by default, or another rung of the ladder (--accel,
// accel/accelerator.h).
#include "raytrace/accel/accelerator.h"
#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"
#include "raytrace/raytrace.h"

namespace rastray::raytrace {

FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  FrameBuffer frame(scene.camera.width, scene.camera.height, scene.background);
  FrameContext f(scene, options);
  start_ray_cost(options, frame);
  const size_t pixels = size_t(f.width()) * size_t(f.height());
  if (options.accel == AccelStructure::Bvh) {
    // The default rung called directly, not through Accelerator's virtual functions.
    Bvh bvh(scene, options.threads);
    trace_pixels(f, bvh, 0, pixels, frame);
  } else {
    std::unique_ptr<Accelerator> accel = make_accelerator(scene, options.accel, options.threads);
    trace_pixels(f, *accel, 0, pixels, frame);
  }
  return frame;
}

}  // namespace rastray::raytrace
