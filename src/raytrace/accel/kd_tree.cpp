#include "raytrace/accel/kd_tree.h"

#include "raytrace/accel/recent_prims.h"

#include <algorithm>
#include <cmath>

#include "raytrace/all_primitives.h"
#include "raytrace/box_test.h"

namespace rastray::raytrace {

namespace {

constexpr int kBins = 32;
constexpr double kTraversalCost = 1, kIntersectCost = 80, kEmptyBonus = 0.5;

// Half the area of cell b in units of `unit` (unit_for of the node's cell, a power of two): the same ratios as in
// world units, without the underflow to 0 of a 1e-23 cell or the overflow to inf of a 1e19 one.
double half_area(const Bounds& b, float unit) {
  const glm::vec3 d = glm::max(b.hi * unit - b.lo * unit, glm::vec3(0));
  return double(d.x * d.y + d.y * d.z + d.z * d.x);
}

// The bin of offset x (in bins from the cell's low side), clamped in double: a box far outside a thin cell
// gives an x beyond any int, and converting that to int is undefined.
// NaN (a box reaching infinity) gives bin 0.
int bin_of(double x) { return x >= kBins - 1 ? kBins - 1 : x > 0 ? int(x) : 0; }

}  // namespace

KdTree::KdTree(const Scene& scene) : scene_(scene) {
  const uint32_t n = uint32_t(scene.primitive_count());
  std::vector<Bounds> boxes(n);
  std::vector<uint32_t> all(n);
  for (uint32_t p = 0; p < n; ++p) {
    bounds_.grow(boxes[p] = primitive_bounds(scene, p));
    all[p] = p;
  }
  if (n == 0) bounds_ = Bounds{glm::vec3(0), glm::vec3(0)};
  max_depth_ = std::min(kStack - 8, int(8 + 1.3 * std::log2(std::max<uint32_t>(n, 1))));
  depth_ = build(all, bounds_, 1, boxes);
}

std::string KdTree::describe() const {
  return std::to_string(nodes_.size()) + " nodes, depth " + std::to_string(depth_) + ", " +
         std::to_string(prims_.size()) + " references";
}

Bounds KdTree::child_cell(const Bounds& cell, const Node& n, bool above) {
  Bounds c = cell;
  (above ? c.lo : c.hi)[n.axis] = n.split;
  return c;
}

int KdTree::build(std::vector<uint32_t>& prims, const Bounds& cell, int depth, const std::vector<Bounds>& boxes) {
  const uint32_t index = uint32_t(nodes_.size());
  nodes_.push_back(Node{});
  auto make_leaf = [&] {
    nodes_[index] = Node{0, 3, uint32_t(prims_.size()), uint32_t(prims.size())};
    prims_.insert(prims_.end(), prims.begin(), prims.end());
    return depth;
  };
  const size_t count = prims.size();
  if (count <= 2 || depth >= max_depth_) return make_leaf();
  // SAH over kBins - 1 planes per axis: lo_in[b] counts boxes starting in bin b, hi_in[b] those ending in it.
  double best_cost = kIntersectCost * double(count);  // the leaf's cost
  int best_axis = -1;
  float best_split = 0;
  const float unit = unit_for(cell);
  const double area = half_area(cell, unit);
  for (int a = 0; a < 3; ++a) {
    const double lo = cell.lo[a], width = double(cell.hi[a]) - lo;
    if (!(width > 0) || !std::isfinite(width)) continue;  // flat, or a box reaching infinity
    int lo_in[kBins] = {}, hi_in[kBins] = {};
    for (uint32_t p : prims) {
      lo_in[bin_of((double(boxes[p].lo[a]) - lo) / width * kBins)]++;
      hi_in[bin_of((double(boxes[p].hi[a]) - lo) / width * kBins)]++;
    }
    // Plane b (between bins b-1 and b): below, the boxes starting before it; above, those ending after it.
    int below = 0, above = int(count);
    for (int b = 1; b < kBins; ++b) {
      below += lo_in[b - 1];
      above -= hi_in[b - 1];
      const float split = float(lo + width * b / kBins);
      Bounds under = cell, over = cell;
      under.hi[a] = over.lo[a] = split;
      const double bonus = (below == 0 || above == 0) ? 1 - kEmptyBonus : 1;
      const double cost = kTraversalCost + kIntersectCost * bonus *
                                               (half_area(under, unit) * below + half_area(over, unit) * above) / area;
      if (cost < best_cost) {
        best_cost = cost;
        best_axis = a;
        best_split = split;
      }
    }
  }
  if (best_axis < 0) return make_leaf();
  // Closed sides: a box touching the plane is listed on both (so a hit on the plane is in either cell).
  std::vector<uint32_t> under, over;
  for (uint32_t p : prims) {
    if (boxes[p].lo[best_axis] <= best_split) under.push_back(p);
    if (boxes[p].hi[best_axis] >= best_split) over.push_back(p);
  }
  if (under.size() == count && over.size() == count) return make_leaf();  // nothing separated
  std::vector<uint32_t>().swap(prims);  // the parent's list is not needed any more
  nodes_[index].axis = uint8_t(best_axis);
  nodes_[index].split = best_split;
  Node split_node = nodes_[index];
  int d_under = build(under, child_cell(cell, split_node, false), depth + 1, boxes);
  nodes_[index].first = uint32_t(nodes_.size());
  int d_over = build(over, child_cell(cell, split_node, true), depth + 1, boxes);
  return std::max(d_under, d_over);
}

namespace {

struct Pending {
  uint32_t node;
  Bounds cell;
  double t_enter;
};

// One query's ray and range, and the slack its ray-triangle test needs of the boxes.
struct RayQuery {
  const geometry::Ray& ray;
  double t_min, t_max;
  BoxSlack slack;
};

// The traversal both queries share: visit_leaf(node) for each leaf the ray enters before limit(), near first;
// stops when it returns true.
template <class VisitLeaf, class Limit>
void traverse(const KdTree& kd, const RayQuery& q, Counters& counters, VisitLeaf visit_leaf, Limit limit) {
  const geometry::Ray& ray = q.ray;
  const double t_min = q.t_min, t_max = q.t_max;
  const BoxSlack& slack = q.slack;
  const glm::dvec3 inv_dir = 1.0 / ray.dir;
  const auto& nodes = kd.nodes();
  Pending stack[160];
  int top = 0;
  auto enter = [&](const Bounds& cell) {
    return ray_box_entry(ray.origin, inv_dir, cell, t_min, t_max, box_growth(slack, ray.origin, cell));
  };
  double t_root = enter(kd.bounds());
  if (std::isinf(t_root)) return;
  stack[top++] = {0, kd.bounds(), t_root};
  while (top > 0) {
    const Pending p = stack[--top];
    if (p.t_enter > limit()) continue;  // entered after the closest hit so far
    ++counters.bvh_nodes_visited;
    const KdTree::Node& n = nodes[p.node];
    if (n.leaf()) {
      if (visit_leaf(n)) return;
      continue;
    }
    const Bounds under = KdTree::child_cell(p.cell, n, false), over = KdTree::child_cell(p.cell, n, true);
    const double t_under = enter(under), t_over = enter(over);
    const Pending a{p.node + 1, under, t_under}, b{n.first, over, t_over};
    const bool under_first = t_under <= t_over;
    // Push the far cell first, so the near one is walked next.
    for (const Pending& q : {under_first ? b : a, under_first ? a : b})
      if (!std::isinf(q.t_enter)) stack[top++] = q;
  }
}

}  // namespace

std::optional<PrimitiveHit> KdTree::closest(const geometry::Ray& ray, double t_min, double t_max,
                                            const geometry::RayTriangleTest& test, Counters& counters) const {
  const BoxSlack slack = box_slack(test);
  const AllPrimitives all{scene_};
  std::optional<PrimitiveHit> best;
  RecentPrims recent;
  auto visit = [&](const Node& n) {
    for (uint32_t i = n.first; i < n.first + n.count; ++i)
      if (!recent.seen(prims_[i])) all.test_one(prims_[i], ray, t_min, t_max, test, best, counters);
    return false;
  };
  traverse(*this, {ray, t_min, t_max, slack}, counters, visit, [&] { return best ? best->t * slack.t_scale : t_max; });
  return best;
}

bool KdTree::occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                      Counters& counters) const {
  bool hit = false;
  RecentPrims recent;
  auto visit = [&](const Node& n) {
    for (uint32_t i = n.first; i < n.first + n.count; ++i) {
      if (recent.seen(prims_[i])) continue;
      ++counters.intersection_tests;
      if (occludes(scene_, test, prims_[i], ray, t_min, t_max)) return hit = true;
    }
    return false;
  };
  traverse(*this, {ray, t_min, t_max, box_slack(test)}, counters, visit, [&] { return t_max; });
  return hit;
}

}  // namespace rastray::raytrace
