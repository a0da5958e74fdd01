// The fast rasterizer: visibility by the tiled z-buffer, then one shading per covered pixel.
#include <algorithm>
#include <cmath>

#include "common/parallel.h"
#include "common/primitive_hit.h"
#include "common/shading.h"
#include "raster/raster.h"
#include "raster/raster_triangles.h"
#include "raster/shadow_map.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

namespace {
double scene_radius(const std::vector<RasterTriangle>& triangles) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const RasterTriangle& t : triangles)
    for (const glm::dvec3& p : t.p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  return triangles.empty() ? 1.0 : std::max(0.5 * glm::length(hi - lo), 1e-12);
}
}  // namespace

FrameBuffer render_fast(const Scene& scene, const RenderOptions& options) {
  const Camera& c = scene.camera;
  CameraFrame cam(c);
  Features features = scene.features();
  FrameBuffer frame(c.width, c.height, scene.background);
  std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, options);
  VisibilityBuffer vb = rasterize(triangles, cam, options.threads, false, frame.counters);

  // Shadow maps only for lights that cast shadows, and only when the scene has any.
  std::vector<std::unique_ptr<CubeShadowMap>> shadow_maps(scene.lights.size());
  if (features.shadows) {
    double radius = scene_radius(triangles);
    int map_size = options.shadow_map_size > 0 ? options.shadow_map_size : std::clamp(std::max(c.width, c.height), 256, 2048);
    for (size_t l = 0; l < scene.lights.size(); ++l)
      if (scene.lights[l].casts_shadows)
        shadow_maps[l] = std::make_unique<CubeShadowMap>(triangles, glm::dvec3(scene.lights[l].position), radius,
                                                         map_size, options.threads, frame.counters);
  }

  // Shading: once per covered pixel, by the same function as every renderer.
  int workers = resolve_threads(options.threads);
  std::vector<Counters> counters(workers);
  parallel_for(size_t(c.height), 4, workers, [&](size_t y0, size_t y1, int worker) {
    std::vector<float> visible(scene.lights.size());
    for (size_t i = y0 * c.width; i < y1 * c.width; ++i) {
      if (vb.source[i] == kNoPrim) continue;
      const RasterTriangle& t = triangles[vb.source[i]];
      SurfaceHit surface;
      if (t.sphere < 0) {
        surface = triangle_surface(scene, t.prim, vb.bary[i], cam.eye);
      } else {
        glm::dvec2 b = vb.bary[i];
        glm::dvec3 p = (1.0 - b.x - b.y) * t.p[0] + b.x * t.p[1] + b.y * t.p[2];
        surface = sphere_surface(scene, size_t(t.sphere), p, cam.eye);
      }
      surface.depth = vb.depth[i];
      for (size_t l = 0; l < scene.lights.size(); ++l) {
        visible[l] = 1.0f;
        if (!needs_shadow_test(scene, features, surface, l)) continue;
        ++counters[worker].shadow_rays;
        if (!shadow_maps[l]->lit(glm::dvec3(surface.position), glm::dvec3(surface.geometric_normal), options.shadow_bias)) visible[l] = 0.0f;
      }
      frame.color[i] = shade(scene, surface, cam.eye, visible, options.texture_filter);
      frame.depth[i] = float(vb.depth[i]);
      frame.prim[i] = t.prim;
    }
  });
  for (const Counters& k : counters) frame.counters += k;
  return frame;
}

}  // namespace rastray::raster
