#include "raytrace/raytrace.h"

#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"

namespace rastray::raytrace {

namespace {
FrameBuffer new_frame(const Scene& scene) { return FrameBuffer(scene.camera.width, scene.camera.height, scene.background); }
}  // namespace

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  FrameBuffer frame = new_frame(scene);
  trace_pixels(scene, CameraFrame(scene.camera), AllPrimitives{scene}, options, 0, frame);  // for each pixel, the body
  return frame;
}

FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  Bvh bvh(scene, options.threads);
  FrameBuffer frame = new_frame(scene);
  trace_pixels(scene, CameraFrame(scene.camera), bvh, options, 0, frame);
  return frame;
}

}  // namespace rastray::raytrace
