#include "raytrace/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rastray::raytrace {

namespace {

constexpr int kBins = 16;
constexpr uint32_t kMaxLeaf = 4;
constexpr int kMaxDepth = 60;  // the traversal stack holds this many nodes
// pbrt's gamma(3) for double: slab distances computed with three roundings are off by at most this much.
constexpr double kGamma3 = 3 * std::numeric_limits<double>::epsilon() / (1 - 3 * std::numeric_limits<double>::epsilon());

Bounds primitive_bounds(const Scene& scene, uint32_t prim) {
  Bounds b;
  if (prim < scene.triangles.size()) {
    for (uint32_t v : scene.triangles[prim].v) b.grow(scene.positions[v]);
  } else {
    const Sphere& s = scene.spheres[prim - scene.triangles.size()];
    float r = s.radius * (1 + 1e-5f);  // a little room for the rounding of the analytic root
    b.lo = s.center - r;
    b.hi = s.center + r;
  }
  return b;
}

// Slab test: the parameter range in which the ray is inside the box, or false. NaN-safe: an axis with a
// zero direction component and the origin on the slab gives NaN, which the comparisons ignore.
inline bool ray_box(const glm::dvec3& origin, const glm::dvec3& inv_dir, const Bounds& b, double t_min, double t_max,
                    double& t_enter) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (double(b.lo[a]) - origin[a]) * inv_dir[a];
    double t1 = (double(b.hi[a]) - origin[a]) * inv_dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t1 *= 1 + 2 * kGamma3;  // conservative: never lose a hit on the box boundary to rounding
    t_min = t0 > t_min ? t0 : t_min;
    t_max = t1 < t_max ? t1 : t_max;
    if (t_min > t_max) return false;
  }
  t_enter = t_min;
  return true;
}

}  // namespace

Bvh::Bvh(const Scene& scene, int threads) : scene_(scene) {
  uint32_t n = uint32_t(scene.primitive_count());
  std::vector<Bounds> bounds(n);
  prims_.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    bounds[i] = primitive_bounds(scene, i);
    prims_[i] = i;
  }
  nodes_.reserve(n > 0 ? 2 * n : 1);
  if (n == 0) {
    nodes_.push_back(BvhNode{});
    return;
  }
  build(bounds, 0, n, 1);
}

uint32_t Bvh::build(std::vector<Bounds>& bounds, uint32_t begin, uint32_t end, int depth) {
  depth_ = std::max(depth_, depth);
  uint32_t index = uint32_t(nodes_.size());
  nodes_.push_back(BvhNode{});
  Bounds box, centroids;
  for (uint32_t i = begin; i < end; ++i) {
    box.grow(bounds[prims_[i]]);
    centroids.grow(bounds[prims_[i]].centroid());
  }
  nodes_[index].bounds = box;
  uint32_t count = end - begin;
  auto make_leaf = [&] {
    nodes_[index].first = begin;
    nodes_[index].count = count;
    return index;
  };
  if (count <= kMaxLeaf || depth >= kMaxDepth) return make_leaf();

  // Binned SAH: bin centroids along each axis, sweep the 15 split planes, keep the cheapest.
  float best_cost = std::numeric_limits<float>::infinity();
  int best_axis = -1, best_split = 0;
  for (int axis = 0; axis < 3; ++axis) {
    float lo = centroids.lo[axis], extent = centroids.hi[axis] - lo;
    if (!(extent > 0)) continue;
    std::array<Bounds, kBins> bin_bounds;
    std::array<uint32_t, kBins> bin_count{};
    for (uint32_t i = begin; i < end; ++i) {
      int b = std::min(kBins - 1, int(kBins * ((bounds[prims_[i]].centroid()[axis] - lo) / extent)));
      bin_count[b]++;
      bin_bounds[b].grow(bounds[prims_[i]]);
    }
    // Right-to-left sweep stores the area-count products of the right sides.
    std::array<float, kBins> right_cost{};
    Bounds right;
    uint32_t right_n = 0;
    for (int b = kBins - 1; b > 0; --b) {
      right.grow(bin_bounds[b]);
      right_n += bin_count[b];
      right_cost[b] = right_n ? right.half_area() * right_n : 0;
    }
    Bounds left;
    uint32_t left_n = 0;
    for (int b = 0; b < kBins - 1; ++b) {
      left.grow(bin_bounds[b]);
      left_n += bin_count[b];
      float cost = (left_n ? left.half_area() * left_n : 0) + right_cost[b + 1];  // SAH, constant terms dropped
      if (left_n && left_n < count && cost < best_cost) {
        best_cost = cost;
        best_axis = axis;
        best_split = b;
      }
    }
  }
  // A leaf is cheaper when splitting saves nothing: cost of testing all here = area * count.
  if (best_axis < 0 || best_cost >= box.half_area() * count) {
    if (best_axis < 0 || count <= 16) return make_leaf();
  }
  float lo = centroids.lo[best_axis], extent = centroids.hi[best_axis] - lo;
  auto goes_left = [&](uint32_t p) {
    int b = std::min(kBins - 1, int(kBins * ((bounds[p].centroid()[best_axis] - lo) / extent)));
    return b <= best_split;
  };
  // std::stable_partition keeps primitive order inside each side: the build is deterministic.
  uint32_t mid = uint32_t(std::stable_partition(prims_.begin() + begin, prims_.begin() + end, goes_left) - prims_.begin());
  if (mid == begin || mid == end) mid = begin + count / 2;
  nodes_[index].axis = uint8_t(best_axis);
  build(bounds, begin, mid, depth + 1);
  uint32_t second = build(bounds, mid, end, depth + 1);
  nodes_[index].first = second;
  nodes_[index].count = 0;
  return index;
}

std::optional<PrimitiveHit> Bvh::closest(const geometry::Ray& ray, double t_min, double t_max,
                                         const geometry::RayTriangleTest& test, Counters& counters) const {
  glm::dvec3 inv_dir = 1.0 / ray.dir;
  bool dir_negative[3] = {inv_dir.x < 0, inv_dir.y < 0, inv_dir.z < 0};
  PrimitiveHit best;
  best.t = t_max;
  bool found = false;
  uint32_t stack[kMaxDepth + 4];
  int top = 0;
  uint32_t node = 0;
  while (true) {
    const BvhNode& n = nodes_[node];
    ++counters.bvh_nodes_visited;
    double t_enter;
    // Visit a node only if its box is entered before the closest hit so far (<= keeps ties).
    if (ray_box(ray.origin, inv_dir, n.bounds, t_min, best.t * (1 + 2 * kGamma3), t_enter)) {
      if (n.count > 0) {
        // Leaf: test its primitives, keep the closest (ties to the lower id).
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          ++counters.intersection_tests;
          // nextafter: a hit at exactly best.t may still win on the lower id.
          auto h = intersect_primitive(scene_, test, prims_[i], ray, t_min, found ? std::nextafter(best.t, INFINITY) : t_max);
          if (h && (!found || closer(h->t, h->prim, best))) {
            best = *h;
            found = true;
          }
        }
      } else {
        // Inner: push the far child, descend into the near one (near by the ray's sign on the split axis).
        uint32_t near = node + 1, far = n.first;
        if (dir_negative[n.axis]) std::swap(near, far);
        stack[top++] = far;
        node = near;
        continue;
      }
    }
    if (top == 0) break;
    node = stack[--top];
  }
  if (!found) return std::nullopt;
  return best;
}

bool Bvh::occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                   Counters& counters) const {
  glm::dvec3 inv_dir = 1.0 / ray.dir;
  uint32_t stack[kMaxDepth + 4];
  int top = 0;
  uint32_t node = 0;
  while (true) {
    const BvhNode& n = nodes_[node];
    ++counters.bvh_nodes_visited;
    double t_enter;
    if (ray_box(ray.origin, inv_dir, n.bounds, t_min, t_max, t_enter)) {
      if (n.count > 0) {
        // Leaf: any hit ends the query.
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          ++counters.intersection_tests;
          if (intersect_primitive(scene_, test, prims_[i], ray, t_min, t_max)) return true;
        }
      } else {
        stack[top++] = n.first;
        node = node + 1;
        continue;
      }
    }
    if (top == 0) break;
    node = stack[--top];
  }
  return false;
}

}  // namespace rastray::raytrace
