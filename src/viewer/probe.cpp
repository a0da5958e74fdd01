#include "viewer/probe.h"

#include "common/shading/primitive_hit.h"
#include "raster/edge_arithmetic.h"
#include "raster/pixel_rules.h"
#include "common/shading/drawn_triangles.h"
#include "raster/triangle_setup.h"
#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"

namespace rastray::viewer {

Prober::Prober() = default;
Prober::~Prober() = default;

PixelProbe Prober::probe(const std::string& renderer, const std::shared_ptr<const Scene>& scene,
                         const RenderOptions& options, const FrameBuffer& frame, int x, int y) {
  PixelProbe p;
  p.x = x;
  p.y = y;
  p.renderer = renderer;
  if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return p;
  size_t i = frame.index(x, y);
  p.depth = frame.depth[i];
  p.prim = frame.prim[i];
  p.color = frame.color[i];
  if (!scene || scene->camera.width != frame.width || scene->camera.height != frame.height) {
    p.note = "the frame is from another scene or size";
    return p;
  }
  if (renderer == "raster") {
    raster_triangles_for(scene, options);
    p.edges = probe_edges(*scene, options, p.prim, x, y);
  } else if (renderer == "raytrace") {
    bvh_for(scene);
    p.ray = probe_ray(*scene, options, true, x, y);
  } else if (renderer == "raytrace-naive" || renderer == "raster-naive") {
    p.ray = probe_ray(*scene, options, false, x, y);
  } else {
    p.note = "values read from the frame (this loop runs inside Mesa)";
  }
  return p;
}

const std::vector<RasterTriangle>& Prober::raster_triangles_for(const std::shared_ptr<const Scene>& scene,
                                                                        const RenderOptions& options) {
  if (!triangles_ || triangles_scene_ != scene || triangles_sphere_segments_ != options.sphere_segments) {
    CameraFrame cam(scene->camera);
    triangles_ = std::make_unique<std::vector<RasterTriangle>>(raster_triangles(*scene, cam, options));
    triangles_scene_ = scene;
    triangles_sphere_segments_ = options.sphere_segments;
  }
  return *triangles_;
}

const raytrace::Bvh& Prober::bvh_for(const std::shared_ptr<const Scene>& scene) {
  // The BVH depends on the geometry only, but it keeps a reference to its scene: keep that one alive.
  if (!bvh_ || bvh_scene_ != scene) {
    bvh_ = std::make_unique<raytrace::Bvh>(*scene, 0);
    bvh_scene_ = scene;
  }
  return *bvh_;
}

EdgeProbe Prober::probe_edges(const Scene& scene, const RenderOptions& options, uint32_t frame_prim, int x, int y) {
  CameraFrame cam(scene.camera);
  // The loop's own rules: snapped vertices and integer edges for fixed point, the tie rule on or off, affine.
  const raster::PixelRules rules = raster::pixel_rules(options);
  const glm::dvec2 centre(x + 0.5, y + 0.5);
  EdgeProbe best;
  bool have = false, best_matches_frame = false;
  const auto& triangles = *triangles_;
  for (uint32_t k = 0; k < triangles.size(); ++k) {
    raster::ScreenTriangle screen[2];
    int n = raster::setup_triangle(triangles[k], k, cam, screen, rules);
    for (int s = 0; s < n; ++s) {
      const raster::ScreenTriangle& t = screen[s];
      if (x < t.x0 || x > t.x1 || y < t.y0 || y > t.y1) continue;
      raster::Coverage c = raster::coverage(t, centre, rules.edges);
      if (!c.inside) continue;
      raster::Interpolated at = rules.perspective ? raster::interpolate(t, c) : raster::interpolate_affine(t, c);
      if (!(at.depth >= cam.near_plane && at.depth <= cam.far_plane)) continue;
      ++best.covering;
      // Keep the one the z-buffer kept: the frame's primitive when it is among them, else the nearest.
      bool matches = triangles[k].prim == frame_prim;
      bool better = !have || (matches && !best_matches_frame) ||
                    (matches == best_matches_frame &&
                     (at.depth < best.depth || (at.depth == best.depth && triangles[k].prim < best.prim)));
      if (!better) continue;
      have = true;
      best_matches_frame = matches;
      int covering = best.covering;
      best = EdgeProbe{};
      best.covering = covering;
      best.subpixel_bits = raster::fixed_bits(rules.edges);
      best.prim = triangles[k].prim;
      best.triangle = k;
      for (int i = 0; i < 3; ++i) {
        best.screen[i] = t.s[i];
        best.edge[i] = c.e[i];
        best.tie_inside[i] = t.tie_inside[i];
      }
      best.depth = at.depth;
      best.bary = at.bary;
    }
  }
  return best;
}

RayProbe Prober::probe_ray(const Scene& scene, const RenderOptions& options, bool use_bvh, int x, int y) {
  CameraFrame cam(scene.camera);
  geometry::RayTriangleTest test{options.ray_triangle, options.precision};
  geometry::Ray ray = camera_ray(cam, x, y);
  double forward = glm::dot(ray.dir, cam.forward);  // t * forward = eye depth
  double t_min = cam.near_plane / forward, t_max = cam.far_plane / forward;
  RayProbe r;
  std::optional<PrimitiveHit> hit;
  if (use_bvh) {
    Counters k;
    hit = bvh_->closest(ray, t_min, t_max, test, k);
    r.primitives_tested = k.intersection_tests;
    r.nodes_visited = k.bvh_nodes_visited;
  } else {
    // Every primitive, in order: the naive raycaster's own inner loop (the naive rasterizer's per-pixel
    // answer is the same, its loops swapped).
    Counters k;
    hit = raytrace::AllPrimitives{scene}.closest(ray, t_min, t_max, test, k);
    r.primitives_tested = k.intersection_tests;
  }
  if (hit) {
    r.hit = true;
    r.prim = hit->prim;
    r.t = hit->t;
    r.bary = {hit->b1, hit->b2};
    r.depth = surface_at(scene, *hit, ray, cam).depth;
  }
  return r;
}

}  // namespace rastray::viewer
