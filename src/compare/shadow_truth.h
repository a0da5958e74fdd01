// The referee for shadow disagreements: a pixel's shadow rays traced again, in double with the watertight
// ray-triangle test, from the exact point where the pixel's ray meets its primitive, with an epsilon of
// 1e-9 of the way to the light (a hundred thousand times below the raycaster's default 1e-4: far above the
// double rounding of the point, far below any occluder's distance in the asset scenes). A shadow map (bias)
// and shadow rays from a float point (epsilon) each trade acne for leaks; this answer has neither, so it
// says which side of a disagreement is right. Every primitive is tested (a box test first): no BVH, which
// lives above compare/ in the layers. Cost on this project's 2-core VM, default scene at 1024x768: 0.3 s
// for its 1 147 shadow pixels, 5 s for the 55 000 acne pixels of --shadow-epsilon 0.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry/boxes.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/surface.h"

namespace rastray {

inline constexpr double kTruthEpsilon = 1e-9;  // the shadow ray starts this fraction of the way to the light

class ShadowTruth {
 public:
  explicit ShadowTruth(const Scene& scene);

  // Where the ray through image point (px, py) meets primitive `prim` (a triangle's plane, even beyond its
  // edges, when `plane` is set), in double; nothing when it misses.
  std::optional<glm::dvec3> point_on(const CameraFrame& cam, uint32_t prim, double px, double py, bool plane) const;
  // Does any primitive but `own` block light `light` from p (t in (kTruthEpsilon, 1 - 1e-4) toward it)?
  bool blocked(const glm::dvec3& p, uint32_t own, size_t light) const;

 private:
  const Scene& scene_;
  std::vector<geometry::Box3> boxes_;  // of every primitive
};

}  // namespace rastray
