// The referee for primary visibility: at a pixel where two renderers show different primitives (or one
// shows none), what does the pixel's camera ray -- the raycaster's own double ray -- exactly hit first, on
// the scene's own float vertices? Every edge side and every order of two planes is decided exactly
// (common/geometry/ray_exact.h), so the answer is the true one for those numbers, and it says when the
// true answer is a tie and which primitives are tied: the first hits of the ray turned infinitesimally to
// either side of every edge it passes exactly (a tie rule may give it to any of them, and to nothing else),
// and the primitives whose planes meet the ray exactly where one of those does. Spheres, tori, cylinders and
// capsules are hit in double (a sphere's stable root, the others' reference roots: analytic_shape.h). Every
// primitive is tested (a box test first): no BVH, which lives above compare/ in the layers; it runs only
// where the two sides disagree.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry/boxes.h"
#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"

namespace rastray {

struct ExactHit {
  uint32_t prim = kNoPrim;  // the primitive the ray meets first with the loops' tie rule (kNoPrim: none)
  bool edge_tie = false;  // the ray passes exactly through an edge, and turning it across gives another answer
  bool depth_tie = false;  // two planes meet the ray at exactly the same point, in front
  // What a tie rule can give the pixel, sorted (kNoPrim last: the background); {prim} when there is no tie.
  std::vector<uint32_t> candidates;
  bool tie() const { return edge_tie || depth_tie; }
  bool is_candidate(uint32_t p) const;
};

// Which side a disagreement favours.
enum class Verdict : uint8_t { None, LeftRight, RightRight, BothWrong, Tie, Count };
inline constexpr const char* kVerdictNames[] = {"none", "left_right", "right_right", "both_wrong", "tie"};
// A tie only where the exact answer is a tie and both sides show one of its candidates; otherwise the side
// showing the true first hit (or, at a tie, a candidate) is right.
Verdict verdict_of(const ExactHit& truth, uint32_t left, uint32_t right);

// The exact depth of one primitive at a pixel, with what its rounding depends on (compare/depth_bound.h).
struct ExactDepth {
  double depth = 0;  // eye depth of the ray's hit (a triangle's plane, a curved surface's reference root)
  double cosine = 1;  // |cos| of the angle between the ray and the surface normal there
  double magnitude = 0;  // the largest coordinate of the hit point or the eye
  double extent = 0;  // the primitive's size: its box's largest side
  double distance = 0;  // from the eye to the hit
};

class VisibilityReferee {
 public:
  VisibilityReferee(const Scene& scene, const CameraFrame& cam);
  // The exact first hit of pixel (x, y)'s camera ray within the camera's near and far planes.
  ExactHit first_hit(int x, int y) const;
  // Does the ray exactly meet primitive prim (its closed triangle, sphere or shape) within the planes?
  bool covers(uint32_t prim, int x, int y) const;
  // The verdict where the left side shows `left` and the right side `right` (two different primitives).
  Verdict judge(int x, int y, uint32_t left, uint32_t right) const;
  // Where the pixel's ray meets primitive prim: a triangle's plane (in double, from the float vertices), a
  // curved surface's nearest root within the planes; nothing when the ray misses a curved surface.
  std::optional<ExactDepth> exact_depth(uint32_t prim, int x, int y) const;

 private:
  struct Touch;
  // Every primitive the ray meets within (t_min, t_max), front to back.
  std::vector<Touch> touches(const geometry::Ray& ray, double t_min, double t_max) const;
  bool in_front(const geometry::Ray& ray, const Touch& a, const Touch& b, int* order) const;
  bool at_same_point(const geometry::Ray& ray, const Touch& a, const Touch& b) const;  // exactly: a depth tie
  // A sphere's stable root, or a torus's, cylinder's or capsule's reference root (analytic_shape.h).
  std::optional<double> analytic_hit(uint32_t prim, const geometry::Ray& ray, double t_min, double t_max) const;

  const Scene& scene_;
  const CameraFrame cam_;
  std::vector<geometry::Box3> boxes_;  // of every primitive
};

}  // namespace rastray
