// The probe of the fast rasterizer: its edge functions at one pixel centre, by the loop's own rules
// (snapped vertices and integer edges for fixed point, the tie rule on or off, affine interpolation).
#include "raster/raster.h"

#include "common/shading/drawn_triangles.h"
#include "raster/deferred_shading.h"
#include "raster/edge_arithmetic.h"
#include "raster/pixel_rules.h"
#include "raster/triangle_setup.h"
#include "raster/zbuffer.h"
#include "common/geometry/ray_exact.h"
#include "common/shading/primitive_hit.h"

namespace rastray::raster {

namespace {

class EdgeExplainer : public PixelExplainer {
 public:
  EdgeExplainer(std::shared_ptr<const Scene> scene, const RenderOptions& options)
      : scene_(std::move(scene)),
        options_(options),
        cam_(scene_->camera),
        triangles_(raster_triangles(*scene_, cam_, options)) {
    Counters k;
    shadow_maps_ = build_shadow_maps(*scene_, scene_->features(), triangles_, options_, k);
  }

  PixelExplanation explain(uint32_t frame_prim, int x, int y) const override {
    const PixelRules rules = pixel_rules(options_);
    const glm::dvec2 centre(x + 0.5, y + 0.5);
    EdgeProbe best;
    bool have = false, best_matches_frame = false;
    for (uint32_t k = 0; k < triangles_.size(); ++k) {
      ScreenTriangle screen[2];
      int n = setup_triangle(triangles_[k], k, cam_, screen, rules);
      for (int s = 0; s < n; ++s) {
        const ScreenTriangle& t = screen[s];
        if (x < t.x0 || x > t.x1 || y < t.y0 || y > t.y1) continue;
        Coverage c = coverage(t, centre, rules.edges);
        // The default loop's exact decisions (zbuffer.h), as the z-buffer took them.
        const PixelPass pass{triangles_, cam_.near_plane, cam_.far_plane, false, rules, &cam_};
        const bool exact = rules.default_body() && near_an_edge(t, c);
        if (exact) c.inside = inside_exactly(t, c, x, y, pass);
        if (!c.inside) continue;
        Interpolated at = rules.perspective ? interpolate(t, c) : interpolate_affine(t, c);
        if (!(at.depth >= cam_.near_plane && at.depth <= cam_.far_plane)) continue;
        ++best.covering;
        // Keep the one the z-buffer kept: the frame's primitive when it is among them, else the nearest.
        bool matches = triangles_[k].prim == frame_prim;
        bool better = !have || (matches && !best_matches_frame) ||
                      (matches == best_matches_frame &&
                       (at.depth < best.depth || (at.depth == best.depth && triangles_[k].prim < best.prim)));
        if (!better) continue;
        have = true;
        best_matches_frame = matches;
        best = describe(t, c, at, k, best.covering, rules);
        if (exact) mark_exact_edges(t, c, x, y, best);
      }
    }
    if (!have) return {best, std::nullopt, {}};
    return {best, std::nullopt, shadows(triangles_[size_t(best.triangle)], best.bary)};
  }

 private:
  // Each light's shadow-map lookup at the surface the pixel shows, as the deferred shading makes it.
  std::vector<ShadowProbe> shadows(const RasterTriangle& t, glm::dvec2 bary) const {
    std::vector<ShadowProbe> out;
    const Features features = scene_->features();
    const ShadingPoint at = shading_point(*scene_, cam_, t, bary);
    for (size_t l = 0; l < scene_->lights.size(); ++l) {
      ShadowProbe p;
      p.light = int(l);
      if (needs_shadow_test(*scene_, features, at.surface, l) && shadow_maps_[l]) {
        const CubeShadowMap::Lookup k = shadow_maps_[l]->lookup(at.point, glm::dvec3(at.surface.geometric_normal),
                                                                options_.shadow_bias, options_.shadow_normal_offset);
        p.tested = true;
        p.lit = k.lit;
        p.face = k.face;
        p.texel_x = k.x;
        p.texel_y = k.y;
        p.stored = k.stored;
        p.compared = k.compared;
        p.bias = options_.shadow_bias;
        p.normal_offset_texels = options_.shadow_normal_offset;
        p.normal_offset = k.offset;
      }
      out.push_back(p);
    }
    return out;
  }

  // The probe of RasterTriangle k (screen triangle t) at the pixel: its edges, tie rules, depth, barycentrics.
  EdgeProbe describe(const ScreenTriangle& t, const Coverage& c, const Interpolated& at, uint32_t k, int covering,
                     const PixelRules& rules) const {
    EdgeProbe e;
    e.covering = covering;
    e.subpixel_bits = fixed_bits(rules.edges);
    e.prim = triangles_[k].prim;
    e.triangle = k;
    for (int i = 0; i < 3; ++i) {
      e.screen[i] = t.s[i];
      e.edge[i] = c.e[i];
      e.tie_inside[i] = t.tie_inside[i];
    }
    e.depth = at.depth;
    e.bary = at.bary;
    return e;
  }

  // Which edges of t the loop decided exactly at (x, y), and how.
  void mark_exact_edges(const ScreenTriangle& t, const Coverage& c, int x, int y, EdgeProbe& e) const {
    const geometry::Ray ray = camera_ray(cam_, x, y);
    for (int i = 0; i < 3; ++i) {
      if (t.world_edge[i] < 0 || std::abs(c.e[i]) > t.edge_bound) continue;
      glm::dvec3 a, b;
      world_edge_points(t, triangles_[t.source], i, a, b);
      e.decided_exactly[i] = true;
      e.exact_inside[i] = t.sign * geometry::ray_edge_side(ray, a, b) > 0;
    }
  }

  std::shared_ptr<const Scene> scene_;
  RenderOptions options_;
  CameraFrame cam_;
  std::vector<RasterTriangle> triangles_;
  ShadowMaps shadow_maps_;  // built once, as the frame's
};

}  // namespace

std::unique_ptr<PixelExplainer> make_edge_explainer(std::shared_ptr<const Scene> scene, const RenderOptions& options) {
  return std::make_unique<EdgeExplainer>(std::move(scene), options);
}

}  // namespace rastray::raster
