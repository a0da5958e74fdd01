// The referee for primary visibility: at a pixel where two renderers show different primitives (or one
// shows none), what does the pixel's camera ray -- the raycaster's own double ray -- exactly hit first, on
// the scene's own float vertices? Every edge side and every order of two planes is decided exactly
// (common/geometry/ray_exact.h), so the answer is the true one for those numbers, and it says when the
// true answer is a tie (the ray exactly through an edge, or two planes exactly equal there): then only a
// tie rule, not arithmetic, decides. Spheres are hit in double (their silhouettes are the tessellation's
// business, not the referee's). Every primitive is tested (a box test first): no BVH, which lives above
// compare/ in the layers; it runs only where the two sides disagree.
#pragma once
#include <cstdint>
#include <vector>

#include "common/geometry/boxes.h"
#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"

namespace rastray {

struct ExactHit {
  uint32_t prim = kNoPrim;  // the primitive the ray meets first (kNoPrim: none)
  bool edge_tie = false;  // the ray passes exactly through the edge of a primitive that would be in front
  bool depth_tie = false;  // the winner's plane and another's are exactly equal there
  bool tie() const { return edge_tie || depth_tie; }
};

// Which side a disagreement favours.
enum class Verdict : uint8_t { None, LeftRight, RightRight, BothWrong, Tie, Count };
inline constexpr const char* kVerdictNames[] = {"none", "left_right", "right_right", "both_wrong", "tie"};

class VisibilityReferee {
 public:
  VisibilityReferee(const Scene& scene, const CameraFrame& cam);
  // The exact first hit of pixel (x, y)'s camera ray within the camera's near and far planes.
  ExactHit first_hit(int x, int y) const;
  // Does the ray exactly meet primitive prim (its closed triangle, sphere or shape) within the planes?
  bool covers(uint32_t prim, int x, int y) const;
  // The verdict where the left side shows `left` and the right side `right` (two different primitives).
  Verdict judge(int x, int y, uint32_t left, uint32_t right) const;

 private:
  // A sphere's stable root, or a torus's, cylinder's or capsule's reference root (analytic_shape.h).
  std::optional<double> analytic_hit(uint32_t prim, const geometry::Ray& ray, double t_min, double t_max) const;

  const Scene& scene_;
  const CameraFrame cam_;
  std::vector<geometry::Box3> boxes_;  // of every primitive
};

}  // namespace rastray
