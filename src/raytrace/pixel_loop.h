// The raycaster's loop body, shared by the naive and the BVH raycaster, by render() and by the cursors:
// one pixel, closest hit, shadow rays, shading. `Accel` answers closest() and occluded() (all primitives,
// or the BVH).
#pragma once
#include <optional>
#include <vector>

#include "common/scene/camera.h"
#include "common/image/framebuffer.h"
#include "common/util/parallel.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/shading.h"

namespace rastray::raytrace {

// The ray through the centre of pixel (x, y) and its t range: the near and far planes.
struct PrimaryRay {
  geometry::Ray ray;
  double t_min = 0, t_max = 0;
};
inline PrimaryRay primary_ray(const CameraFrame& cam, int x, int y) {
  geometry::Ray ray = camera_ray(cam, x, y);
  double forward = glm::dot(ray.dir, cam.forward);  // t * forward = eye depth; clip at near and far
  return {ray, cam.near_plane / forward, cam.far_plane / forward};
}

// The end of a pixel whose closest hit is known: shadow rays, shading, the frame write.
// visible[l] is left 1 when light l reaches the point, 0 when it is occluded.
template <class Accel>
void shade_hit(const Scene& scene, const Features& features, const CameraFrame& cam, const Accel& accel,
               const RenderOptions& options, const geometry::RayTriangleTest& test, const geometry::Ray& ray,
               const PrimitiveHit& hit, int x, int y, FrameBuffer& frame, Counters& counters,
               std::vector<float>& visible) {
  SurfaceHit surface = surface_at(scene, hit, ray, cam);
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    visible[l] = 1.0f;
    if (!needs_shadow_test(scene, features, surface, l)) continue;
    ShadowRay s = shadow_ray(surface, scene.lights[l], options);
    ++counters.shadow_rays;
    if (accel.occluded(s.ray, s.t_min, s.t_max, test, counters)) visible[l] = 0.0f;
  }
  size_t i = frame.index(x, y);
  frame.color[i] = shade(scene, surface, cam.eye, visible, options.texture_filter);
  frame.depth[i] = float(surface.depth);
  frame.prim[i] = hit.prim;
}

// One whole pixel: the closest hit along its ray, then shade_hit. Returns the hit.
template <class Accel>
std::optional<PrimitiveHit> trace_pixel(const Scene& scene, const Features& features, const CameraFrame& cam,
                                        const Accel& accel, const RenderOptions& options, int x, int y,
                                        FrameBuffer& frame, Counters& counters, std::vector<float>& visible) {
  geometry::RayTriangleTest test{options.ray_triangle, options.precision};
  PrimaryRay r = primary_ray(cam, x, y);
  auto hit = accel.closest(r.ray, r.t_min, r.t_max, test, counters);
  if (hit) shade_hit(scene, features, cam, accel, options, test, r.ray, *hit, x, y, frame, counters, visible);
  return hit;
}

// Pixels [first, width x height) in scan order, rows handed to the workers: render()'s loop (from pixel 0)
// and a cursor's run to the end (from where it is). Adds its counts to frame.counters.
template <class Accel>
void trace_pixels(const Scene& scene, const CameraFrame& cam, const Accel& accel, const RenderOptions& options,
                  size_t first, FrameBuffer& frame) {
  Features features = scene.features();
  const size_t width = size_t(frame.width), pixels = width * frame.height;
  int workers = resolve_threads(options.threads);
  std::vector<Counters> counters(workers);
  parallel_for(pixels - first, width, workers, [&](size_t b, size_t e, int worker) {
    std::vector<float> visible(scene.lights.size());
    Counters local;  // added once a row: workers' Counters side by side share a cache line
    int x = int((first + b) % width), y = int((first + b) / width);
    for (size_t i = first + b; i < first + e; ++i) {
      trace_pixel(scene, features, cam, accel, options, x, y, frame, local, visible);
      if (++x == frame.width) x = 0, ++y;
    }
    counters[worker] += local;
  });
  for (const Counters& k : counters) frame.counters += k;
}

// The naive "acceleration": every primitive, in order, for every ray.
struct AllPrimitives {
  const Scene& scene;

  // The inner iteration: primitive p against the ray, `best` kept the closest. Returns p's hit, if any.
  std::optional<PrimitiveHit> test_one(uint32_t p, const geometry::Ray& ray, double t_min, double t_max,
                                       const geometry::RayTriangleTest& test, std::optional<PrimitiveHit>& best,
                                       Counters& counters) const {
    ++counters.intersection_tests;
    // Every primitive is tested over the whole range and closer() picks (equal t: the lower id). Narrowing
    // the range to the best t so far would make the winner depend on the order: a test checks its range in
    // its own arithmetic (watertight: t_scaled against t_max * det), which can disagree with comparing the
    // divided t's when two hits are within rounding of each other, so the BVH's order would pick another.
    auto h = intersect_primitive(scene, test, p, ray, t_min, t_max);
    if (h && (!best || closer(h->t, h->prim, *best))) best = h;
    return h;
  }

  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const {
    std::optional<PrimitiveHit> best;
    for (uint32_t p = 0; p < scene.primitive_count(); ++p) test_one(p, ray, t_min, t_max, test, best, counters);
    return best;
  }

  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const {
    for (uint32_t p = 0; p < scene.primitive_count(); ++p) {
      ++counters.intersection_tests;
      if (intersect_primitive(scene, test, p, ray, t_min, t_max)) return true;
    }
    return false;
  }
};

}  // namespace rastray::raytrace
