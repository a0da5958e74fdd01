// The fast path of the BVH: the binary tree of bvh.h collapsed to 8-wide nodes (Dammertz et al., "Shallow
// Bounding Volume Hierarchies for Fast SIMD Ray Tracing of Incoherent Rays", 2008; Embree's BVH8), each
// step testing eight boxes (AVX, 8 floats) or four triangles (AVX2, 4 doubles) at once.
//
//   Step 1, collapse: an 8-wide node takes a binary node's children and, while it has room, replaces the
//     largest inner child by that child's two children. Same boxes, a third of the levels: traversal waits
//     on memory once per level, so fewer levels is most of the gain.
//   Step 2, leaves of four triangles: each binary leaf (1..4 primitives) becomes one block of its vertices
//     stored lane by lane (structure of arrays), ready for 4-wide loads.
//   Step 3, float slab test, eight boxes at once, conservative: the ray origin rounded outward to float on
//     each axis and the exit distance widened by 2 gamma(3) (pbrt), so rounding never drops a box a hit is in.
//   Step 4, ordered traversal: the hit children in the order the ray enters them, the far ones stacked with
//     their entry distance and skipped on the way back when the closest hit is already nearer; the stacked
//     nodes and leaves are prefetched, so their memory arrives while the near child is walked.
//   Step 5, watertight test four triangles at once (watertight4.h): the same double-precision operations
//     as geometry::ray_triangle_watertight<double>, lane by lane, so the same bits; lanes with a zero edge
//     value (the tie rule) and spheres go to the scalar test.
//
//   Packets (wide_bvh_packets.cpp): up to eight coherent rays walk the tree together, one node load for all,
//     each ray with its own active bit, box test and shrinking limit; its leaves as in step 5.
//
// The traversal is compiled for AVX2 (function attributes, not flags for the whole file) and used only
// when the CPU has it (supported()); otherwise Bvh keeps the scalar path.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/primitive_hit.h"
#include "common/util/uninitialized.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

class WideBvh {
 public:
  static constexpr int kWidth = 8;
  // Collapses the binary tree; with threads > 1 (0: all cores) the root's subtrees on several threads, into
  // the same arrays.
  WideBvh(const Scene& scene, const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims, int threads = 1);
  // This build targets x86-64 and this CPU has AVX2.
  static bool supported();

  // Rays the float slab test can bound: finite origin within 1e30, direction components 0 or within
  // [1e-30, 1e30] (1/d then fits a float), t_min >= 0. Others take the scalar path.
  static bool traceable(const geometry::Ray& ray, double t_min);
  // As Bvh::closest / Bvh::occluded with the watertight test in double, for a traceable ray.
  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max, Counters& counters) const;
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, Counters& counters) const;
  // closest() for the packet's rays in `rays` (bit r: ray r, each traceable), walked together
  // (wide_bvh_packets.cpp): hits[r] is what closest() gives ray r, bit for bit.
  void closest_packet(const RayPacket& packet, int rays, std::optional<PrimitiveHit>* hits, Counters& counters) const;

  // Eight child boxes (lanes), bounds[lo/hi][axis][lane]; child >= 0 a node, < 0 the leaf ~child, kEmpty none
  // (an empty lane's box is inverted: lo = +inf, hi = -inf, so no ray enters it). 256 bytes.
  struct alignas(64) Node {
    float bounds[2][3][kWidth];
    int32_t child[kWidth];
  };
  // Up to four primitives; the triangles' vertices as p[vertex][axis][lane] (exact in float: scene positions are).
  struct alignas(64) Leaf {  // 192 bytes: three whole cache lines
    float p[3][3][4];
    uint32_t prim[4];
    uint8_t count = 0;  // lanes in use
    uint8_t scalar_lanes = 0;  // bit per lane: a sphere, tested by the scalar code
  };
  static constexpr int32_t kEmpty = INT32_MIN;

  const std::vector<Node, Uninitialized<Node>>& nodes() const { return parts_.nodes; }
  // The binary root's box: every primitive's, so every child box of the wide tree is inside it.
  const Bounds& bounds() const { return bounds_; }
  const std::vector<Leaf, Uninitialized<Leaf>>& leaves() const { return parts_.leaves; }

 private:
  // Below this many binary nodes the collapse stays on one thread (a thread costs more than it saves).
  static constexpr size_t kParallelCollapseMin = 65536;
  struct Parts {  // the wide nodes and leaves, the root first; sized once, then written in place
    std::vector<Node, Uninitialized<Node>> nodes;
    std::vector<Leaf, Uninitialized<Leaf>> leaves;
  };
  struct Children {  // the binary nodes that become one wide node's lanes
    uint32_t binary[kWidth];
    int n = 0;
  };
  struct Count {  // wide nodes and leaves a subtree's collapse makes
    size_t nodes = 0, leaves = 0;
  };
  struct Cursor {  // where the collapse writes its next node and leaf
    int32_t node = 0, leaf = 0;
  };
  static Count count_under(const std::vector<BvhNode>& nodes, uint32_t binary_node);
  static Children gather_children(const std::vector<BvhNode>& nodes, uint32_t binary_node);
  static void fill_node(Node& node, const std::vector<BvhNode>& nodes, const Children& kids, const int32_t* child);
  int32_t collapse(const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims, uint32_t binary_node,
                   Cursor& at);
  int32_t make_leaf(const BvhNode& leaf, const std::vector<uint32_t>& prims, Cursor& at);

  const Scene& scene_;
  Parts parts_;
  Bounds bounds_;
};

}  // namespace rastray::raytrace
