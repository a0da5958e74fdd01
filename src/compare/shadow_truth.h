// The referee for shadow disagreements: a pixel's shadow rays traced again, in double with the watertight
// ray-triangle test and the torus's default root finder, from the exact point where the pixel's ray meets its
// primitive. The ray starts off that surface by the point's rounding-error bound and skips, per primitive, only
// the rounding of its test near the origin (shadow_hit, near_hit_bound.h): a world-space bound, the same at any
// distance of the light, never a fraction of the way. The pixel's own primitive is tested too when it is
// curved (a torus, cylinder, capsule or sphere can shadow itself; a flat triangle cannot): its root at the
// origin is excluded by the offset and the bound, not by skipping the shape. A shadow map (bias) and shadow
// rays from a float point (epsilon) each trade acne for leaks; this answer has neither, so it says which side
// of a disagreement is right. Every primitive is tested (a box test first): no BVH, which lives above
// compare/ in the layers. Cost on this project's 2-core VM, default scene at 1024x768: 0.3 s for its 1 147
// shadow pixels, 5 s for the 55 000 acne pixels of --shadow-epsilon 0.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry/boxes.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/surface.h"

namespace rastray {

class ShadowTruth {
 public:
  explicit ShadowTruth(const Scene& scene);

  // Where the ray through image point (px, py) meets primitive `prim` (a triangle's plane, even beyond its
  // edges, when `plane` is set), in double; nothing when it misses.
  std::optional<glm::dvec3> point_on(const CameraFrame& cam, uint32_t prim, double px, double py, bool plane) const;
  // Does any primitive block light `light` from the exact surface point `at` (its own primitive too when it is
  // curved)? The ray is shadow_ray()'s default: off the surface by at.point_error, t in (0, 1 - 1e-4).
  bool blocked(const SurfaceHit& at, size_t light) const;

 private:
  const Scene& scene_;
  std::vector<geometry::Box3> boxes_;  // of every primitive
};

}  // namespace rastray
