#include "raster/deferred_shading.h"

#include <algorithm>
#include <limits>
#include <tuple>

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

namespace {
// Refuses the maps before any is allocated when they would pass the budget (cube_shadow_faces.h): the texels of
// every face's rectangle or, when that does not fit, of the faces with something in view (the others keep none);
// held besides are the scene, its frame and the triangles drawn.
void check_memory(const Scene& scene, const std::vector<FaceRects>& rects, const std::vector<const CubeFaces*>& faces,
                  const std::vector<RasterTriangle>& triangles, const RenderOptions& options, int map_size) {
  if (!options.memory.limited()) return;
  const uint64_t held = bytes_plus(scene_and_frame_bytes(scene), bytes_times(triangles.size(), kDrawnTriangleBytes));
  auto check = [&](bool culled) {
    uint64_t kept = 0, largest = 0;
    size_t lights = 0;
    for (size_t l = 0; l < faces.size(); ++l) {
      if (!faces[l]) continue;
      ++lights;
      const uint8_t in_view = culled ? faces_in_view(triangles, *faces[l], rects[l]) : uint8_t(0x3F);
      for (int f = 0; f < 6; ++f) {
        const PixelRect& r = rects[l][size_t(f)];
        const uint64_t texels =
            empty(r) || !(in_view >> f & 1) ? 0 : uint64_t(r.x1 - r.x0 + 1) * uint64_t(r.y1 - r.y0 + 1);
        kept += texels;
        largest = std::max(largest, texels);
      }
    }
    return std::tuple{kept, largest, lights};
  };
  auto [kept, largest, lights] = check(false);
  if (!shadow_maps_fit(options, kept, largest, held)) std::tie(kept, largest, lights) = check(true);
  check_shadow_map_memory(options, map_size, lights, kept, largest, held);
}
}  // namespace

ShadowMaps build_shadow_maps(const Scene& scene, const Features& features, const std::vector<RasterTriangle>& triangles,
                             const RenderOptions& options, Counters& counters, const LookedUpFrom* from) {
  ShadowMaps maps(scene.lights.size());
  if (!features.shadows) return maps;
  double radius = scene_radius(triangles);
  int map_size = shadow_map_size(options, scene.camera);
  std::vector<std::unique_ptr<CubeFaces>> faces(scene.lights.size());
  std::vector<const CubeFaces*> each(scene.lights.size(), nullptr);
  for (size_t l = 0; l < scene.lights.size(); ++l)
    if (scene.lights[l].casts_shadows) {
      faces[l] = std::make_unique<CubeFaces>(glm::dvec3(scene.lights[l].position), radius, map_size);
      each[l] = faces[l].get();
    }
  std::vector<FaceRects> rects(scene.lights.size(), whole_faces(map_size));
  if (from) rects = looked_up_texels(scene, triangles, options, each, *from);
  check_memory(scene, rects, each, triangles, options, map_size);
  for (size_t l = 0; l < scene.lights.size(); ++l)
    if (faces[l]) maps[l] = std::make_unique<CubeShadowMap>(triangles, *faces[l], rects[l], options.threads, counters);
  return maps;
}

namespace {
void extend(PixelRect& r, int x, int y) {
  r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x), std::max(r.y1, y)};
}
std::vector<FaceRects> no_texels(size_t lights) {
  FaceRects none;
  none.fill(PixelRect{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1});
  return std::vector<FaceRects>(lights, none);
}
}  // namespace

// The point and geometric normal a lookup of a visibility-buffer sample starts from, as shading_point() gives
// them (the same expressions on the same numbers) but without the rest of the surface: a sphere's normal is
// the direction from its centre, a scene triangle's the normalized cross product of its edges; a torus's,
// cylinder's or capsule's point is projected onto the shape, so its normal comes from its whole surface.
struct LookupStart {
  glm::dvec3 point;
  glm::vec3 geometric_normal;
};
LookupStart lookup_start(const Scene& scene, const CameraFrame& cam, const RasterTriangle& t, glm::dvec2 bary) {
  const glm::dvec3 point = (1.0 - bary.x - bary.y) * t.p[0] + bary.x * t.p[1] + bary.y * t.p[2];
  if (t.sphere >= 0) {
    const glm::dvec3 c(scene.spheres[t.prim - scene.triangles.size()].center);
    return {point, glm::vec3(glm::normalize(point - c))};
  }
  if (t.analytic < 0) return {point, glm::vec3(glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0])))};
  auto [surface, at] = shading_point(scene, cam, t, bary);
  return {at, surface.geometric_normal};
}

std::vector<FaceRects> looked_up_texels(const Scene& scene, const std::vector<RasterTriangle>& triangles,
                                        const RenderOptions& options, const std::vector<const CubeFaces*>& faces,
                                        const LookedUpFrom& from) {
  const size_t lights = scene.lights.size(), width = size_t(from.vb.width);
  const int workers = resolve_threads(options.threads);
  std::vector<std::vector<FaceRects>> per_worker(size_t(workers), no_texels(lights));
  // Every covered pixel, rows in parallel, whether shading will look it up or not (a superset: the test is
  // on the shading normal, which this does not compute). The lookup flips the normal towards the light, so
  // its sign (shading faces it to the viewer) matters only when the normal is exactly across the light's
  // direction: then both signs' texels.
  parallel_for(size_t(from.vb.height), 4, workers, [&](size_t y0, size_t y1, int worker) {
    std::vector<FaceRects> rects = per_worker[size_t(worker)];
    for (size_t i = y0 * width; i < y1 * width; ++i) {
      if (from.vb.source[i] == kNoPrim) continue;
      const LookupStart start = lookup_start(scene, from.cam, triangles[from.vb.source[i]], from.vb.bary[i]);
      const glm::dvec3 normal(start.geometric_normal);
      for (size_t l = 0; l < lights; ++l) {
        if (!faces[l]) continue;
        for (int sign = 0; sign < 2; ++sign) {
          const CubeFaces::Texel t =
              faces[l]->texel(start.point, sign ? -normal : normal, options.shadow_normal_offset);
          if (t.face >= 0) extend(rects[l][size_t(t.face)], t.x, t.y);
          if (glm::dot(normal, faces[l]->light() - start.point) != 0) break;
        }
      }
    }
    per_worker[size_t(worker)] = rects;
  });
  std::vector<FaceRects> all = no_texels(lights);
  for (const std::vector<FaceRects>& w : per_worker)
    for (size_t l = 0; l < lights; ++l)
      for (size_t f = 0; f < 6; ++f) {
        const PixelRect& r = w[l][f];
        if (empty(r)) continue;
        extend(all[l][f], r.x0, r.y0);
        extend(all[l][f], r.x1, r.y1);
      }
  return all;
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
