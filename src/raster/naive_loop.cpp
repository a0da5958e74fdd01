#include "raster/naive_loop.h"

#include "common/shading/shading.h"
#include "common/util/parallel.h"

namespace rastray::raster {

void write_pixel(const FrameContext& f, const PrimitiveHit& hit, const SurfaceHit& surface,
                 std::span<const float> light_visible, size_t i, FrameBuffer& frame) {
  frame.color[i] = shade(f.scene, surface, f.cam.eye, light_visible, f.options.texture_filter);
  frame.depth[i] = float(surface.depth);
  frame.prim[i] = hit.prim;
  frame.set_shadowed(i, light_visible);
}

std::vector<float> finish_naive(const FrameContext& f, const HitBuffer& best, FrameBuffer& frame,
                                uint32_t* shadow_tests) {
  const Scene& scene = f.scene;
  const RenderOptions& options = f.options;
  const Camera& c = scene.camera;
  const CameraFrame& cam = f.cam;
  const Features& features = f.features;
  const geometry::RayTriangleTest& test = f.test;
  const size_t pixels = size_t(c.width) * c.height, lights = scene.lights.size();
  const uint32_t prims = uint32_t(scene.primitive_count());
  int workers = resolve_threads(options.threads);
  std::vector<Counters> counters(workers);
  size_t band = (size_t(c.height) + workers - 1) / workers;  // rows per worker, as the loop's bands

  // The visible surface of every covered pixel.
  std::vector<SurfaceHit> surfaces(pixels);
  for (size_t i = 0; i < pixels; ++i)
    if (best[i]) surfaces[i] = surface_at(scene, *best[i], camera_ray(cam, int(i % c.width), int(i / c.width)), cam);
  // Shadows, loops swapped as well: for each light, for each primitive, for each pixel still lit.
  std::vector<float> visible(pixels * lights, 1.0f);
  for (size_t l = 0; l < lights; ++l) {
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
          if (!rays[i] || visible[i * lights + l] == 0.0f) continue;
          ++counters[worker].intersection_tests;
          if (shadow_tests) ++shadow_tests[i];  // the band's own pixels: no other worker writes them
          if (occludes(scene, test, p, rays[i]->ray, rays[i]->t_min, rays[i]->t_max)) visible[i * lights + l] = 0.0f;
        }
      }
    });
  }
  for (size_t i = 0; i < pixels; ++i)
    if (best[i])
      write_pixel(f, *best[i], surfaces[i], std::span<const float>(visible).subspan(i * lights, lights), i, frame);
  for (const Counters& k : counters) frame.counters += k;
  return visible;
}

}  // namespace rastray::raster
