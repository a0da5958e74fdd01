// A bounding volume hierarchy over a scene's primitives (triangles and spheres):
// binned SAH build (Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007),
// a flat node array, and traversal with an explicit stack, near child first (pbrt-v4 BVHAggregate).
#pragma once
#include <optional>
#include <vector>
#include <glm/glm.hpp>

#include "common/framebuffer.h"
#include "common/primitive_hit.h"
#include "common/scene.h"

namespace rastray::raytrace {

struct Bounds {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  void grow(const Bounds& b) { lo = glm::min(lo, b.lo); hi = glm::max(hi, b.hi); }
  void grow(glm::vec3 p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  glm::vec3 centroid() const { return 0.5f * (lo + hi); }
  float half_area() const { glm::vec3 d = glm::max(hi - lo, glm::vec3(0)); return d.x * d.y + d.y * d.z + d.z * d.x; }
};

struct BvhNode {
  Bounds bounds;
  uint32_t first = 0;  // leaf: first index into prims; inner: index of the second child (first is next)
  uint32_t count = 0;  // leaf: number of primitives; inner: 0
  uint8_t axis = 0;    // inner: split axis, for near-child-first order
};

class Bvh {
 public:
  explicit Bvh(const Scene& scene, int threads = 1);

  // The closest primitive hit in (t_min, t_max), ties to the lower id (as the naive loop).
  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const;
  // Any primitive hit in (t_min, t_max): the shadow-ray query, stopping at the first.
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const;

  const std::vector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& prims() const { return prims_; }
  int depth() const { return depth_; }

 private:
  uint32_t build(std::vector<Bounds>& bounds, uint32_t begin, uint32_t end, int depth);

  const Scene& scene_;
  std::vector<BvhNode> nodes_;
  std::vector<uint32_t> prims_;
  int depth_ = 0;
};

}  // namespace rastray::raytrace
