// Bvh::closest replayed one node at a time, for the fast raycaster's cursor to show and trace.
// The cursor's frame and counters still come from Bvh::closest itself (trace_pixel): the walk only shows
// the order. It mirrors the traversal of bvh.cpp (near child first by the ray's sign on the split axis, boxes
// entered before the closest hit so far, conservative slab test), so its node and test counts match it;
// a test (StepBvhWalk) says so.
#pragma once
#include <optional>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/shading/primitive_hit.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

class BvhWalk {
 public:
  // One primitive tested in a leaf.
  struct LeafTest {
    uint32_t prim = 0;
    std::optional<PrimitiveHit> hit;  // within the t range at the time
    bool became_closest = false;
  };
  // One visited node: its box test and, for an entered leaf, its primitives' tests.
  struct Visit {
    uint32_t node = 0;
    bool entered = false;
    bool leaf = false;
    std::vector<LeafTest> tests;
  };

  BvhWalk(const Scene& scene, const Bvh& bvh) : scene_(scene), bvh_(bvh) {}

  // Starts the walk for a ray with t in (t_min, t_max).
  void start(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test);
  bool done() const { return done_; }
  // Visits the next node (counting the visit and the primitive tests into `counters`).
  const Visit& step(Counters& counters);
  const std::optional<PrimitiveHit>& closest() const { return best_; }

 private:
  const Scene& scene_;
  const Bvh& bvh_;
  geometry::Ray ray_;
  geometry::RayTriangleTest test_;
  glm::dvec3 inv_dir_{0};
  double t_min_ = 0, t_max_ = 0;
  std::optional<PrimitiveHit> best_;
  std::vector<uint32_t> stack_;
  uint32_t node_ = 0;
  bool done_ = true;
  Visit visit_;
};

}  // namespace rastray::raytrace
