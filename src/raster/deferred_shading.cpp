#include "raster/deferred_shading.h"

#include <algorithm>

#include "common/shading/cube_shadow_faces.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/shading.h"
#include "common/util/parallel.h"

namespace rastray::raster {

namespace {
double scene_radius(const std::vector<RasterTriangle>& triangles) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const RasterTriangle& t : triangles)
    for (const glm::dvec3& p : t.p) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return triangles.empty() ? 1.0 : std::max(0.5 * glm::length(hi - lo), 1e-12);
}
}  // namespace

ShadowMaps build_shadow_maps(const Scene& scene, const Features& features, const std::vector<RasterTriangle>& triangles,
                             const RenderOptions& options, Counters& counters) {
  ShadowMaps maps(scene.lights.size());
  if (!features.shadows) return maps;
  double radius = scene_radius(triangles);
  const Camera& c = scene.camera;
  int map_size = shadow_map_size(options, c);
  for (size_t l = 0; l < scene.lights.size(); ++l)
    if (scene.lights[l].casts_shadows)
      maps[l] = std::make_unique<CubeShadowMap>(triangles, glm::dvec3(scene.lights[l].position), radius, map_size,
                                                options.threads, counters);
  return maps;
}

ShadingPoint shading_point(const Scene& scene, const CameraFrame& cam, const RasterTriangle& t, glm::dvec2 bary) {
  if (!t.tessellated()) {
    SurfaceHit surface = triangle_surface(scene, t.prim, bary, cam.eye);
    return {surface, surface.point};
  }
  // A tessellated sphere or shape: the point on its triangle, shaded as the analytic surface there.
  glm::dvec3 point = (1.0 - bary.x - bary.y) * t.p[0] + bary.x * t.p[1] + bary.y * t.p[2];
  return {analytic_or_triangle_surface(scene, PrimitiveHit{t.prim, 0, 0, 0}, point, cam.eye), point};
}

void shade_pixel(const DeferredShading& s, const VisibilityBuffer& vb, size_t i, std::span<float> visible,
                 FrameBuffer& frame, Counters& counters) {
  const RasterTriangle& t = s.triangles[vb.source[i]];
  auto [surface, point] = shading_point(s.scene, s.cam, t, vb.bary[i]);
  surface.depth = vb.depth[i];
  for (size_t l = 0; l < s.scene.lights.size(); ++l) {
    visible[l] = 1.0f;
    if (!needs_shadow_test(s.scene, s.features, surface, l) || !s.shadow_maps[l]) continue;
    ++counters.shadow_rays;
    if (!s.shadow_maps[l]->lit(point, glm::dvec3(surface.geometric_normal), s.options.shadow_bias,
                                s.options.shadow_normal_offset))
      visible[l] = 0.0f;
  }
  frame.color[i] = shade(s.scene, surface, s.cam.eye, visible, s.options.texture_filter);
  frame.depth[i] = float(vb.depth[i]);
  frame.prim[i] = t.prim;
  frame.set_shadowed(i, visible);
}

void shade_visible_pixels(const DeferredShading& s, const VisibilityBuffer& vb, FrameBuffer& frame,
                          std::vector<float>* visibility) {
  const size_t lights = s.scene.lights.size(), width = size_t(vb.width);
  if (visibility) visibility->assign(size_t(vb.width) * vb.height * lights, 1.0f);
  int workers = resolve_threads(s.options.threads);
  std::vector<Counters> counters(workers);
  parallel_for(size_t(vb.height), 4, workers, [&](size_t y0, size_t y1, int worker) {
    std::vector<float> visible(lights);
    Counters local;  // added once a chunk: workers' Counters side by side share a cache line
    for (size_t i = y0 * width; i < y1 * width; ++i) {
      if (vb.source[i] == kNoPrim) continue;
      shade_pixel(s, vb, i, visible, frame, local);
      if (visibility) std::copy(visible.begin(), visible.end(), visibility->begin() + i * lights);
    }
    counters[worker] += local;
  });
  for (const Counters& k : counters) frame.counters += k;
}

}  // namespace rastray::raster
