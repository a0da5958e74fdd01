// The fast rasterizer: visibility by the tiled z-buffer, then one shading per covered pixel.
#include <algorithm>

#include "common/shading/drawn_triangles.h"
#include "raster/deferred_shading.h"
#include "raster/raster.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

namespace {
// What the cost maps do not hold: the frame's counters but the camera pass's coverage and depth tests, which
// are all at pixels (the maps); the shadow maps' passes, whole-block tests, set-up and lookups are elsewhere.
Counters counted_elsewhere(const Counters& frame, const Counters& camera_pass) {
  Counters k = frame;
  k.intersection_tests -= camera_pass.intersection_tests;
  k.depth_tests_passed -= camera_pass.depth_tests_passed;
  k.depth_tests_failed -= camera_pass.depth_tests_failed;
  return k;
}
}  // namespace

// Its stages (FrameBuffer::stages): frame buffers; triangle set-up (projection, clipping, the analytic shapes'
// tessellations); the visibility pass (coverage and depth of every triangle); the cube shadow maps; shading
// (one per covered pixel, with its shadow-map lookups).
FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  StageClock clock;
  const Camera& c = scene.camera;
  CameraFrame cam(c);
  Features features = scene.features();
  FrameBuffer frame(c.width, c.height, scene.background);
  clock.lap(frame.stages, "frame buffers");
  std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, options);
  clock.lap(frame.stages, "triangle set-up");
  PixelCostMaps maps{};
  if (options.cost_map)
    maps = {frame.cost.start(CostKind::EdgeTests).data(), frame.cost.start(CostKind::DepthTests).data()};
  Counters camera_pass;
  VisibilityBuffer vb = rasterize({triangles, cam, options.threads, false, pixel_rules(options),
                                   options.raster_traversal, options.cost_map ? &maps : nullptr},
                                  camera_pass);
  frame.counters += camera_pass;
  clock.lap(frame.stages, "visibility pass");
  // Shadow maps only for lights that cast shadows, and only when the scene has any. Whole faces: the maps
  // cut to the texels the visible points look up (build_shadow_maps with LookedUpFrom) give the same frame,
  // but finding those texels costs more than the texels saved (docs/performance.md, "Scissored shadow maps").
  ShadowMaps shadow_maps = build_shadow_maps(scene, features, triangles, options, frame.counters);
  clock.lap(frame.stages, "shadow maps");
  // Shading: once per covered pixel, by the same function as every renderer.
  shade_visible_pixels({scene, cam, features, options, triangles, shadow_maps}, vb, frame);
  clock.lap(frame.stages, "shading");
  if (options.cost_map) frame.cost.elsewhere = counted_elsewhere(frame.counters, camera_pass);
  return frame;
}

size_t primary_pass(const Scene& scene, const RenderOptions& options) {
  const CameraFrame cam(scene.camera);
  std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, options);
  Counters k;
  VisibilityBuffer vb =
      rasterize({triangles, cam, options.threads, false, pixel_rules(options), options.raster_traversal}, k);
  return vb.source.size() - size_t(std::count(vb.source.begin(), vb.source.end(), kNoPrim));
}

}  // namespace rastray::raster
