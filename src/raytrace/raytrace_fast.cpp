// The fast raycaster: the naive raycaster's loop (raytrace_naive.cpp) with an acceleration structure in place
// of the list of every primitive: the binned-SAH BVH by default, or another rung of the ladder (--accel,
// accel/accelerator.h).
#include "raytrace/accel/accelerator.h"
#include "raytrace/accel_memory.h"
#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"
#include "raytrace/raytrace.h"
#include "raytrace/staged_pixel_loop.h"

namespace rastray::raytrace {

// Its stages (FrameBuffer::stages): frame buffers; the acceleration structure's build; primary rays (the
// closest hit of every pixel); shadow rays; shading (the surface at the hit, Blinn-Phong).
FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  check_accel_memory(scene, options);  // before the frame and the structure are allocated
  StageClock clock;
  FrameBuffer frame(scene.camera.width, scene.camera.height, scene.background);
  FrameContext f(scene, options);
  start_ray_cost(options, frame);
  clock.lap(frame.stages, "frame buffers");
  if (options.accel == AccelStructure::Bvh) {
    // The default rung called directly, not through Accelerator's virtual functions.
    Bvh bvh(scene, options.threads);
    clock.lap(frame.stages, "BVH build");
    trace_frame_in_stages(f, bvh, frame);
  } else {
    std::unique_ptr<Accelerator> accel = make_accelerator(scene, options.accel, options.threads);
    clock.lap(frame.stages, std::string(name_of(options.accel, kAccelNames)) + " build");
    trace_frame_in_stages(f, *accel, frame);
  }
  return frame;
}

}  // namespace rastray::raytrace
