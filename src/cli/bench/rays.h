// The rays `rastray bench` times, the same for our BVH and for Embree: one primary ray per pixel (closest
// hit only, no shading; the raycaster's own camera rays and t range) and the shadow rays of the points
// those rays see (the raycaster's own shadow rays, one per point and light that needs a test).
#pragma once
#include <cstdint>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/render_options.h"
#include "common/util/parallel.h"
#include "raytrace/bvh.h"

namespace rastray::bench {

// One worker's counters on a cache line of its own: the queries bump them per ray, and two workers' counters
// side by side would make the line bounce between cores (the peers count nothing).
struct alignas(64) PaddedCounters {
  Counters counters;
};

// For each pixel (rows in parallel) the closest primitive along its camera ray, clipped to near and far
// as the raycaster clips it. closest(ray, t_min, t_max, worker) returns a primitive id or kNoPrim.
template <class Closest>
void primary_visibility(const Scene& scene, int threads, std::vector<uint32_t>& prim, Closest&& closest) {
  const CameraFrame cam(scene.camera);
  const int width = scene.camera.width;
  prim.assign(size_t(width) * scene.camera.height, kNoPrim);
  parallel_for(size_t(scene.camera.height), 1, threads, [&](size_t y0, size_t y1, int worker) {
    for (size_t y = y0; y < y1; ++y)
      for (int x = 0; x < width; ++x) {
        geometry::Ray ray = camera_ray(cam, x, int(y));
        double forward = glm::dot(ray.dir, cam.forward);  // t * forward = eye depth
        prim[y * width + x] = closest(ray, cam.near_plane / forward, cam.far_plane / forward, worker);
      }
  });
}

// The shadow rays of every visible point (found with our BVH): what the raycaster casts after shading's
// needs_shadow_test.
std::vector<ShadowRay> visible_shadow_rays(const Scene& scene, const raytrace::Bvh& bvh, const RenderOptions& options);

// How many of `rays` are occluded, in chunks over `threads` workers; occluded(ray, t_min, t_max, worker).
template <class Occluded>
size_t count_occluded(const std::vector<ShadowRay>& rays, int threads, Occluded&& occluded) {
  std::vector<size_t> per_worker(size_t(resolve_threads(threads)), 0);
  parallel_for(rays.size(), 1024, threads, [&](size_t b, size_t e, int worker) {
    size_t n = 0;
    for (size_t i = b; i < e; ++i) n += occluded(rays[i].ray, rays[i].t_min, rays[i].t_max, worker) ? 1 : 0;
    per_worker[worker] += n;
  });
  size_t total = 0;
  for (size_t n : per_worker) total += n;
  return total;
}

}  // namespace rastray::bench
