// The naive rasterizer: the naive raycaster's two loops in the other order.
#include <optional>

#include "common/camera.h"
#include "common/parallel.h"
#include "common/primitive_hit.h"
#include "common/shading.h"
#include "raster/raster.h"

namespace rastray::raster {

FrameBuffer render_naive(const Scene& scene, const RenderOptions& options) {
  const Camera& c = scene.camera;
  CameraFrame cam(c);
  Features features = scene.features();
  geometry::RayTriangleTest test{options.ray_triangle, options.precision};
  FrameBuffer frame(c.width, c.height, scene.background);
  const size_t pixels = size_t(c.width) * c.height;
  std::vector<std::optional<PrimitiveHit>> best(pixels);  // the z-buffer, in ray parameter t
  int workers = resolve_threads(options.threads);
  std::vector<Counters> counters(workers);
  const uint32_t prims = uint32_t(scene.primitive_count());
  // Each worker owns a band of rows and runs the whole loop order on it: for each primitive, each pixel.
  size_t band = (size_t(c.height) + workers - 1) / workers;
  parallel_for(size_t(c.height), band, workers, [&](size_t y0, size_t y1, int worker) {
    Counters& k = counters[worker];
    for (uint32_t p = 0; p < prims; ++p) {
      for (size_t y = y0; y < y1; ++y) {
        for (int x = 0; x < c.width; ++x) {
          geometry::Ray ray = camera_ray(cam, x, int(y));
          double forward = glm::dot(ray.dir, cam.forward);
          std::optional<PrimitiveHit>& b = best[size_t(y) * c.width + x];
          ++k.intersection_tests;
          // Depth test in t: strictly closer wins, so an equal t keeps the earlier (lower) id.
          auto h = intersect_primitive(scene, test, p, ray, cam.near_plane / forward, b ? b->t : cam.far_plane / forward);
          if (h && (!b || closer(h->t, h->prim, *b))) {
            b = h;
            ++k.depth_tests_passed;
          }
        }
      }
    }
  });
  // The visible surface of every covered pixel.
  std::vector<SurfaceHit> surfaces(pixels);
  for (size_t i = 0; i < pixels; ++i)
    if (best[i]) surfaces[i] = surface_at(scene, *best[i], camera_ray(cam, int(i % c.width), int(i / c.width)), cam);
  // Shadows, loops swapped as well: for each light, for each primitive, for each pixel still lit.
  std::vector<std::vector<float>> visible(pixels, std::vector<float>(scene.lights.size(), 1.0f));
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    std::vector<std::optional<ShadowRay>> rays(pixels);
    for (size_t i = 0; i < pixels; ++i) {
      if (best[i] && needs_shadow_test(scene, features, surfaces[i], l)) {
        rays[i] = shadow_ray(surfaces[i], scene.lights[l], options);
        ++counters[0].shadow_rays;
      }
    }
    parallel_for(pixels, band * c.width, workers, [&](size_t i0, size_t i1, int worker) {
      for (uint32_t p = 0; p < prims; ++p) {
        for (size_t i = i0; i < i1; ++i) {
          if (!rays[i] || visible[i][l] == 0.0f) continue;
          ++counters[worker].intersection_tests;
          if (intersect_primitive(scene, test, p, rays[i]->ray, rays[i]->t_min, rays[i]->t_max)) visible[i][l] = 0.0f;
        }
      }
    });
  }
  for (size_t i = 0; i < pixels; ++i) {
    if (!best[i]) continue;
    frame.color[i] = shade(scene, surfaces[i], cam.eye, visible[i], options.texture_filter);
    frame.depth[i] = float(surfaces[i].depth);
    frame.prim[i] = best[i]->prim;
  }
  for (const Counters& k : counters) frame.counters += k;
  return frame;
}

}  // namespace rastray::raster
