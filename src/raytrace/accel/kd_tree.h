// A kd-tree (Bentley 1975; for ray tracing Havran's thesis, 2000, and pbrt's KdTreeAccel): space cut by
// axis-aligned planes into disjoint cells; a primitive whose box straddles a plane is listed on both sides.
//
//   build      top-down, the plane chosen by the surface area heuristic among 32 binned candidates per axis:
//              cost = traversal + intersect * (area_left n_left + area_right n_right) / area, with a bonus for
//              an empty side (pbrt: 80 per test, 1 per step, 0.5 off for an empty side); a node becomes a leaf
//              when no plane beats testing its primitives, at 2 or fewer, or at depth 8 + 1.3 log2 N;
//   traversal  an explicit stack of (node, cell, entry distance), near cell first; each child's cell is the
//              parent's cut at the plane and is tested by the BVH's conservative slab test (box_test.h), so a
//              ray along or across the plane never loses a hit to rounding; a stacked cell entered after the
//              closest hit so far is skipped ("rope-free": no neighbour links between leaves).
#pragma once
#include <vector>

#include "raytrace/accel/accelerator.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

class KdTree : public Accelerator {
 public:
  explicit KdTree(const Scene& scene);

  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const override;
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const override;
  size_t memory_bytes() const override { return nodes_.size() * sizeof(Node) + prims_.size() * sizeof(uint32_t); }
  std::string describe() const override;

  struct Node {
    float split = 0;  // inner: the plane's coordinate on `axis`
    uint8_t axis = 3;  // 0, 1, 2: inner; 3: leaf
    uint32_t first = 0;  // inner: the index of the child above the plane (the one below is next); leaf: into prims
    uint32_t count = 0;  // leaf: how many primitives
    bool leaf() const { return axis == 3; }
  };
  const std::vector<Node>& nodes() const { return nodes_; }
  const Bounds& bounds() const { return bounds_; }
  int depth() const { return depth_; }
  // Cell `cell` cut at node n's plane: the part below (above = false) or above it.
  static Bounds child_cell(const Bounds& cell, const Node& n, bool above);

 private:
  static constexpr int kStack = 128;
  int build(std::vector<uint32_t>& prims, const Bounds& cell, int depth, const std::vector<Bounds>& boxes);

  const Scene& scene_;
  Bounds bounds_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> prims_;
  int depth_ = 0;
  int max_depth_ = 0;
};

}  // namespace rastray::raytrace
