// The fast raycaster's loop with its time split into stages: each row's primary rays first, then their
// shadow rays, then their shading. Every pixel computes what trace_pixel (pixel_loop.h) computes, by the same
// functions, so the frame is the same bit for bit; only the order of the work within a row changes, so that a
// clock read per stage and row (not per pixel) can tell where the time goes.
#pragma once
#include <array>
#include <chrono>
#include <optional>
#include <vector>

#include "raytrace/pixel_loop.h"

namespace rastray::raytrace {

// Thread-seconds spent in each stage, summed over the workers.
struct RayStageSeconds {
  double primary = 0, shadow = 0, shading = 0;
  RayStageSeconds& operator+=(const RayStageSeconds& o) {
    primary += o.primary, shadow += o.shadow, shading += o.shading;
    return *this;
  }
};

// A worker's buffers for one row's pixels between the stages.
struct RowBuffers {
  std::vector<std::optional<PrimitiveHit>> hits;
  std::vector<geometry::Ray> rays;
  std::vector<SurfaceHit> surfaces;  // of the pixels that hit, in order
  std::vector<float> visible;  // pixel-major: visible[p * lights + l]
};

// Pixels [first, end) of the frame in scan order.
struct PixelSpan {
  size_t first, end;
};

template <class Accel>
void trace_row_in_stages(const FrameContext& f, const Accel& accel, PixelSpan span, PixelWork& work, RowBuffers& row,
                         RayStageSeconds& seconds) {
  const size_t first = span.first, end = span.end;
  using Clock = std::chrono::steady_clock;
  const size_t n = end - first, width = size_t(f.width()), lights = f.scene.lights.size();
  row.hits.resize(n);
  row.rays.resize(n);
  row.visible.assign(n * lights, 1.0f);
  Counters& k = work.counters;
  const bool cost = f.options.cost_map;
  CostMap& map = work.frame.cost;
  auto t0 = Clock::now();
  // 1. The closest hit of every pixel's primary ray.
  for (size_t p = 0; p < n; ++p) {
    const size_t i = first + p;
    PrimaryRay r = primary_ray(f.cam, int(i % width), int(i / width));
    row.rays[p] = r.ray;
    const uint64_t tests0 = k.intersection_tests, nodes0 = k.bvh_nodes_visited;
    row.hits[p] = accel.closest(r.ray, r.t_min, r.t_max, f.test, k);
    if (cost) {
      map.of(CostKind::PrimaryTests)[i] = uint32_t(k.intersection_tests - tests0);
      map.of(CostKind::PrimaryNodes)[i] = uint32_t(k.bvh_nodes_visited - nodes0);
    }
  }
  auto t1 = Clock::now();
  // 2. The surface at every hit (shading's part), then its shadow rays (shade_hit's tests, in its order).
  std::vector<SurfaceHit>& surfaces = row.surfaces;
  surfaces.clear();
  for (size_t p = 0; p < n; ++p)
    if (row.hits[p]) surfaces.push_back(surface_at(f.scene, *row.hits[p], row.rays[p], f.cam));
  auto t1s = Clock::now();
  size_t hit_index = 0;
  for (size_t p = 0; p < n; ++p) {
    if (!row.hits[p]) continue;
    const SurfaceHit& surface = surfaces[hit_index++];
    const uint64_t tests0 = k.intersection_tests, nodes0 = k.bvh_nodes_visited;
    for (size_t l = 0; l < lights; ++l) {
      if (!needs_shadow_test(f.scene, f.features, surface, l)) continue;
      ShadowRay s = shadow_ray(surface, f.scene.lights[l], f.options);
      ++k.shadow_rays;
      if (accel.occluded(s.ray, s.t_min, s.t_max, f.test, k)) row.visible[p * lights + l] = 0.0f;
    }
    if (cost) {
      const size_t i = first + p;
      map.of(CostKind::ShadowTests)[i] = uint32_t(k.intersection_tests - tests0);
      map.of(CostKind::ShadowNodes)[i] = uint32_t(k.bvh_nodes_visited - nodes0);
    }
  }
  auto t2 = Clock::now();
  // 3. Shading and the frame's writes.
  size_t next = 0;
  for (size_t p = 0; p < n; ++p) {
    if (!row.hits[p]) continue;
    const SurfaceHit& surface = surfaces[next++];
    std::copy(row.visible.begin() + p * lights, row.visible.begin() + (p + 1) * lights, work.visible.begin());
    const size_t i = first + p;
    work.frame.color[i] = shade(f.scene, surface, f.cam.eye, work.visible, f.options.texture_filter);
    work.frame.depth[i] = float(surface.depth);
    work.frame.prim[i] = row.hits[p]->prim;
    work.frame.set_shadowed(i, work.visible);
  }
  auto t3 = Clock::now();
  auto between = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  seconds.primary += between(t0, t1);
  seconds.shadow += between(t1s, t2);
  seconds.shading += between(t1, t1s) + between(t2, t3);
}

// Every pixel of the frame, rows handed to the workers as trace_pixels does; the loop's wall time is split
// into the stages in proportion to the workers' time in each (the workers run the stages interleaved).
template <class Accel>
void trace_frame_in_stages(const FrameContext& f, const Accel& accel, FrameBuffer& frame) {
  auto start = std::chrono::steady_clock::now();
  const size_t width = size_t(frame.width), pixels = width * size_t(frame.height);
  int workers = resolve_threads(f.options.threads);
  std::vector<Counters> counters(workers);
  std::vector<RayStageSeconds> seconds(workers);
  std::vector<RowBuffers> rows(workers);  // each worker's, kept from row to row
  parallel_for(pixels, width, workers, [&](size_t b, size_t e, int worker) {
    std::vector<float> visible(f.scene.lights.size());
    Counters local;
    PixelWork work{frame, local, visible};
    trace_row_in_stages(f, accel, {b, e}, work, rows[worker], seconds[worker]);
    counters[worker] += local;
  });
  RayStageSeconds total;
  for (int w = 0; w < workers; ++w) {
    frame.counters += counters[w];
    total += seconds[w];
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double busy = total.primary + total.shadow + total.shading;
  const double share = busy > 0 ? wall / busy : 0;
  frame.stages.push_back({"primary rays", total.primary * share});
  frame.stages.push_back({"shadow rays", total.shadow * share});
  frame.stages.push_back({"shading", total.shading * share});
}

}  // namespace rastray::raytrace
