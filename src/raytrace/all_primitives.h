// The naive raycaster's inner loop: every primitive, in order, for every ray -- the "acceleration
// structure" that accelerates nothing, with the same closest() and occluded() as the BVH.
#pragma once
#include <optional>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/primitive_hit.h"

namespace rastray::raytrace {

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
    if (h && (!best || closer(scene, test, ray, *h, *best))) best = h;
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
      if (occludes(scene, test, p, ray, t_min, t_max)) return true;
    }
    return false;
  }
};

}  // namespace rastray::raytrace
