// The raycaster's loop body, shared by the naive and the BVH raycaster, by render() and by the cursors:
// one pixel, closest hit, shadow rays, shading. `Accel` answers closest() and occluded() (all primitives,
// or the BVH).
#pragma once
#include <optional>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/shading/frame_context.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/shading.h"
#include "common/util/parallel.h"

namespace rastray::raytrace {

// The end of a pixel whose closest hit is known: shadow rays, shading, the frame write.
// work.visible[l] is left 1 when light l reaches the point, 0 when it is occluded.
template <class Accel>
void shade_hit(const FrameContext& f, const Accel& accel, const geometry::Ray& ray, const PrimitiveHit& hit, int x,
               int y, PixelWork& work) {
  SurfaceHit surface = surface_at(f.scene, hit, ray, f.cam);
  for (size_t l = 0; l < f.scene.lights.size(); ++l) {
    work.visible[l] = 1.0f;
    if (!needs_shadow_test(f.scene, f.features, surface, l)) continue;
    ShadowRay s = shadow_ray(surface, f.scene.lights[l], f.options);
    ++work.counters.shadow_rays;
    if (accel.occluded(s.ray, s.t_min, s.t_max, f.test, work.counters)) work.visible[l] = 0.0f;
  }
  size_t i = work.frame.index(x, y);
  work.frame.color[i] = shade(f.scene, surface, f.cam.eye, work.visible, f.options.texture_filter);
  work.frame.depth[i] = float(surface.depth);
  work.frame.prim[i] = hit.prim;
  work.frame.set_shadowed(i, work.visible);
}

// One whole pixel: the closest hit along its ray, then shade_hit. Returns the hit. With options.cost_map the
// pixel's share of the counters goes into the frame's cost maps (start_ray_cost): the primary ray's tests and
// node visits, then its shadow rays'.
template <class Accel>
std::optional<PrimitiveHit> trace_pixel(const FrameContext& f, const Accel& accel, int x, int y, PixelWork& work) {
  PrimaryRay r = primary_ray(f.cam, x, y);
  if (!f.options.cost_map) {
    auto hit = accel.closest(r.ray, r.t_min, r.t_max, f.test, work.counters);
    if (hit) shade_hit(f, accel, r.ray, *hit, x, y, work);
    return hit;
  }
  Counters& k = work.counters;
  const uint64_t tests0 = k.intersection_tests, nodes0 = k.bvh_nodes_visited;
  auto hit = accel.closest(r.ray, r.t_min, r.t_max, f.test, k);
  const uint64_t tests1 = k.intersection_tests, nodes1 = k.bvh_nodes_visited;
  if (hit) shade_hit(f, accel, r.ray, *hit, x, y, work);
  CostMap& cost = work.frame.cost;
  const size_t i = work.frame.index(x, y);
  cost.of(CostKind::PrimaryTests)[i] = uint32_t(tests1 - tests0);
  cost.of(CostKind::PrimaryNodes)[i] = uint32_t(nodes1 - nodes0);
  cost.of(CostKind::ShadowTests)[i] = uint32_t(k.intersection_tests - tests1);
  cost.of(CostKind::ShadowNodes)[i] = uint32_t(k.bvh_nodes_visited - nodes1);
  return hit;
}

// The raycasters' cost maps, all zero, when options.cost_map asks for them.
inline void start_ray_cost(const RenderOptions& options, FrameBuffer& frame) {
  if (!options.cost_map) return;
  for (CostKind k : {CostKind::PrimaryTests, CostKind::PrimaryNodes, CostKind::ShadowTests, CostKind::ShadowNodes})
    frame.cost.start(k);
}

// Pixels [first, end) in scan order, on one worker: for each pixel, the body.
template <class Accel>
void trace_span(const FrameContext& f, const Accel& accel, size_t first, size_t end, PixelWork& work) {
  const size_t width = size_t(f.width());
  int x = int(first % width), y = int(first / width);
  for (size_t i = first; i < end; ++i) {
    trace_pixel(f, accel, x, y, work);
    if (++x == f.width()) x = 0, ++y;
  }
}

// Pixels [first, width x height) in scan order, rows handed to the workers: render()'s loop (from pixel 0),
// a cursor's run to the end (from where it is) and a progressive panel's rows (pixels of whole rows).
// Adds its counts to frame.counters.
template <class Accel>
void trace_pixels(const FrameContext& f, const Accel& accel, size_t first, size_t end, FrameBuffer& frame) {
  const size_t width = size_t(frame.width);
  int workers = resolve_threads(f.options.threads);
  std::vector<Counters> counters(workers);
  parallel_for(end - first, width, workers, [&](size_t b, size_t e, int worker) {
    std::vector<float> visible(f.scene.lights.size());
    Counters local;  // added once a row: workers' Counters side by side share a cache line
    PixelWork work{frame, local, visible};
    trace_span(f, accel, first + b, first + e, work);
    counters[worker] += local;
  });
  for (const Counters& k : counters) frame.counters += k;
}

}  // namespace rastray::raytrace
