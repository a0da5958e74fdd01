// The fast rasterizer: visibility by the tiled z-buffer, then one shading per covered pixel.
#include "common/shading/drawn_triangles.h"
#include "raster/deferred_shading.h"
#include "raster/raster.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  const Camera& c = scene.camera;
  CameraFrame cam(c);
  Features features = scene.features();
  FrameBuffer frame(c.width, c.height, scene.background);
  std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, options);
  VisibilityBuffer vb = rasterize({triangles, cam, options.threads, false, pixel_rules(options)}, frame.counters);
  // Shadow maps only for lights that cast shadows, and only when the scene has any.
  ShadowMaps shadow_maps = build_shadow_maps(scene, features, triangles, options, frame.counters);
  // Shading: once per covered pixel, by the same function as every renderer.
  shade_visible_pixels({scene, cam, features, options, triangles, shadow_maps}, vb, frame);
  return frame;
}

}  // namespace rastray::raster
