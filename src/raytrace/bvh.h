// A bounding volume hierarchy over a scene's primitives (triangles and spheres).
//
//   build      binned SAH (Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007):
//              16 bins, leaves of at most 4 primitives, the two halves of large nodes built on two threads
//              (bvh_build.cpp). The tree does not depend on the thread count.
//   layout     a flat array of 32-byte nodes with float bounds, depth first: an inner node's first child
//              is the next node, its second child is at `first`.
//   traversal  two paths, the same hits bit for bit:
//              - closest_scalar / occluded_scalar, the teaching path: an explicit stack, near child first by
//                the ray's sign on the split axis, a conservative double slab test, every primitive through
//                intersect_primitive (pbrt-v4 BVHAggregate::Intersect);
//              - closest / occluded, the fast path when this CPU has AVX2 and the test is watertight in
//                double (the default): the same tree collapsed to 8-wide nodes, eight boxes or four
//                triangles per step (wide_bvh.h). Otherwise closest / occluded are the teaching path.
#pragma once
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/primitive_hit.h"

namespace rastray::raytrace {

struct Bounds {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  void grow(const Bounds& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  void grow(glm::vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::vec3 centroid() const { return 0.5f * (lo + hi); }
  float half_area() const {
    glm::vec3 d = glm::max(hi - lo, glm::vec3(0));
    return d.x * d.y + d.y * d.z + d.z * d.x;
  }
};

// The power of two that brings a magnitude m > 0 to [1, 2), kept within 2^+-126 so that it is a normal float
// (1 for m = 0, inf or NaN). Multiplying by it rounds nothing unless the product underflows, so a builder that
// measures areas or bin scales in these units gets the same answers as in world units, without the area of a
// 1e-30 box underflowing, that of a 1e20 box overflowing, or bins / extent overflowing for a denormal extent.
inline float unit_for(float m) {
  if (!(m > 0) || !(m <= std::numeric_limits<float>::max())) return 1.0f;
  return std::ldexp(1.0f, std::clamp(-std::ilogb(m), -126, 126));
}
inline float unit_for(const Bounds& b) {
  const glm::vec3 m = glm::max(glm::abs(b.lo), glm::abs(b.hi));
  return unit_for(std::max({m.x, m.y, m.z}));
}

// 32 bytes: two nodes share a 64-byte cache line.
struct BvhNode {
  Bounds bounds;
  uint32_t first = 0;  // leaf: first index into prims; inner: index of the second child (first is next)
  uint16_t count = 0;  // leaf: number of primitives (1..4); inner: 0
  uint8_t axis = 0;  // inner: split axis, for near-child-first order
  uint8_t unused = 0;  // the last byte, named so that it is always 0: trees compare byte for byte
};
static_assert(sizeof(BvhNode) == 32, "BvhNode is meant to be 32 bytes");

class WideBvh;

// Up to eight rays traced together (closest_packet): coherent camera rays, e.g. eight pixels of a row.
struct RayPacket {
  static constexpr int kSize = 8;
  geometry::Ray ray[kSize];
  double t_min[kSize], t_max[kSize];
  int count = 0;  // rays 0..count-1 are in use
};

// How build_bvh splits a node: the binned surface area heuristic (default), or half the primitives on each side
// along the longest axis of their centroids (the object median: the ladder's "bvh-median" rung, which shows
// what the SAH buys on meshes of very unequal triangles).
enum class BvhSplit { Sah, Median };

// A box that surely holds primitive `prim`: a triangle's float corners, a sphere's box rounded outward.
Bounds primitive_bounds(const Scene& scene, uint32_t prim);

class Bvh {
 public:
  enum class Traversal { Fastest, Scalar };
  // Builds over all of the scene's primitives with up to `threads` threads (0: all cores). Traversal::Scalar
  // keeps closest/occluded on the teaching path whatever the CPU (the bench compares the two).
  explicit Bvh(const Scene& scene, int threads = 1, Traversal traversal = Traversal::Fastest,
               BvhSplit split = BvhSplit::Sah);

  // The closest primitive hit in (t_min, t_max), ties to the lower id (as the naive loop).
  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const;
  // Any primitive hit in (t_min, t_max): the shadow-ray query, stopping at the first.
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const;

  // closest() for each of the packet's rays, bit for bit, into hits[0..count-1]. On the wide path the
  // traceable rays walk the wide tree together (wide_bvh_packets.cpp); the others take closest_scalar.
  void closest_packet(const RayPacket& packet, const geometry::RayTriangleTest& test, std::optional<PrimitiveHit>* hits,
                      Counters& counters) const;

  // The teaching path, whatever the CPU: what the stepping cursor's BvhWalk replays node for node.
  std::optional<PrimitiveHit> closest_scalar(const geometry::Ray& ray, double t_min, double t_max,
                                             const geometry::RayTriangleTest& test, Counters& counters) const;
  bool occluded_scalar(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                       Counters& counters) const;

  const std::vector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& prims() const { return prims_; }
  int depth() const { return depth_; }
  // Whether closest/occluded take the wide (AVX2) path for this test.
  bool uses_wide_path(const geometry::RayTriangleTest& test) const;

 private:
  const Scene& scene_;
  std::vector<BvhNode> nodes_;
  std::vector<uint32_t> prims_;
  int depth_ = 0;
  std::shared_ptr<const WideBvh> wide_;  // null: no AVX2, Traversal::Scalar, or no primitives
};

// The binned SAH build of bvh_build.cpp: fills `nodes` (depth first, root at 0) and `prims` (leaf ranges
// index it), returns the depth. Deterministic: the same tree for every thread count.
int build_bvh(const Scene& scene, int threads, std::vector<BvhNode>& nodes, std::vector<uint32_t>& prims,
              BvhSplit split = BvhSplit::Sah);

// The largest depth build_bvh makes (it splits at the object median below a fixed depth); traversal stacks
// are sized from it.
inline constexpr int kBvhMaxDepth = 64;

}  // namespace rastray::raytrace
