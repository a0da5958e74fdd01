// The probe of the raycasters: the pixel's ray against every primitive (the naive loop's inner loop; the
// naive rasterizer's per-pixel answer is the same, its loops swapped) or through the BVH.
#include "raytrace/raytrace.h"

#include "raytrace/accel/accelerator.h"
#include "raytrace/accel_memory.h"
#include "raytrace/all_primitives.h"
#include "raytrace/bvh.h"
#include "raytrace/pixel_loop.h"

namespace rastray::raytrace {

namespace {

class RayExplainer : public PixelExplainer {
 public:
  RayExplainer(std::shared_ptr<const Scene> scene, const RenderOptions& options, bool use_bvh)
      : scene_(std::move(scene)), options_(options), cam_(scene_->camera) {
    // They keep a reference to the scene we hold.
    if (use_bvh) check_accel_memory(*scene_, options);
    if (use_bvh && options.accel == AccelStructure::Bvh) bvh_ = std::make_unique<Bvh>(*scene_, 0);
    if (use_bvh && options.accel != AccelStructure::Bvh) accel_ = make_accelerator(*scene_, options.accel, 0);
  }

  PixelExplanation explain(uint32_t /*frame_prim*/, int x, int y) const override {
    geometry::RayTriangleTest test{options_.ray_triangle, options_.precision, options_.roots};
    PrimaryRay r = primary_ray(cam_, x, y);
    RayProbe probe;
    Counters k;
    std::optional<PrimitiveHit> hit = bvh_     ? bvh_->closest(r.ray, r.t_min, r.t_max, test, k)
                                      : accel_ ? accel_->closest(r.ray, r.t_min, r.t_max, test, k)
                                               : AllPrimitives{*scene_}.closest(r.ray, r.t_min, r.t_max, test, k);
    probe.primitives_tested = k.intersection_tests;
    probe.nodes_visited = k.bvh_nodes_visited;
    probe.through_bvh = bvh_ != nullptr || accel_ != nullptr;
    if (hit) {
      probe.hit = true;
      probe.prim = hit->prim;
      probe.t = hit->t;
      probe.bary = {hit->b1, hit->b2};
      SurfaceHit surface = surface_at(*scene_, *hit, r.ray, cam_);
      probe.depth = surface.depth;
      return {std::nullopt, probe, shadows(surface, test)};
    }
    return {std::nullopt, probe, {}};
  }

  // Each light's shadow ray from the surface, as the loop casts it (shade_hit), and its nearest occluder.
  std::vector<ShadowProbe> shadows(const SurfaceHit& surface, const geometry::RayTriangleTest& test) const {
    std::vector<ShadowProbe> out;
    const Features features = scene_->features();
    for (size_t l = 0; l < scene_->lights.size(); ++l) {
      ShadowProbe p;
      p.light = int(l);
      p.by_ray = true;
      if (needs_shadow_test(*scene_, features, surface, l)) {
        ShadowRay s = shadow_ray(surface, scene_->lights[l], options_);
        Counters k;
        p.tested = true;
        p.origin = s.ray.origin;
        p.offset = glm::length(s.ray.origin - surface.point);
        p.t_min = s.t_min;
        p.t_max = s.t_max;
        p.lit = !(bvh_     ? bvh_->occluded(s.ray, s.t_min, s.t_max, test, k)
                  : accel_ ? accel_->occluded(s.ray, s.t_min, s.t_max, test, k)
                           : AllPrimitives{*scene_}.occluded(s.ray, s.t_min, s.t_max, test, k));
        // The nearest primitive that blocks the ray as the loop's query counts blocking (shadow_hit).
        for (uint32_t prim = 0; prim < scene_->primitive_count(); ++prim) {
          auto h = shadow_hit(*scene_, test, prim, s.ray, s.t_min, s.t_max);
          if (h && (p.occluder == kNoPrim || h->t < p.hit_t)) {
            p.occluder = h->prim;
            p.hit_t = h->t;
          }
        }
      }
      out.push_back(p);
    }
    return out;
  }

 private:
  std::shared_ptr<const Scene> scene_;
  RenderOptions options_;
  CameraFrame cam_;
  std::unique_ptr<Bvh> bvh_;
  std::unique_ptr<Accelerator> accel_;  // --accel other than bvh
};

}  // namespace

std::unique_ptr<PixelExplainer> make_naive_explainer(std::shared_ptr<const Scene> scene, const RenderOptions& options) {
  return std::make_unique<RayExplainer>(std::move(scene), options, false);
}

std::unique_ptr<PixelExplainer> make_fast_explainer(std::shared_ptr<const Scene> scene, const RenderOptions& options) {
  return std::make_unique<RayExplainer>(std::move(scene), options, true);
}

}  // namespace rastray::raytrace
