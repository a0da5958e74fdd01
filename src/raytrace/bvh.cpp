#include "raytrace/bvh.h"

#include <cmath>
#include <limits>
#include <utility>

#include "raytrace/wide_bvh.h"

namespace rastray::raytrace {

namespace {

// pbrt's gamma(3) for double: slab distances computed with three roundings are off by at most this much.
constexpr double kGamma3 = 3 * std::numeric_limits<double>::epsilon() / (1 - 3 * std::numeric_limits<double>::epsilon());

// Slab test: the parameter range in which the ray is inside the box, or false. NaN-safe: an axis with a
// zero direction component and the origin on the slab gives NaN, which the comparisons ignore.
inline bool ray_box(const glm::dvec3& origin, const glm::dvec3& inv_dir, const Bounds& b, double t_min, double t_max) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (double(b.lo[a]) - origin[a]) * inv_dir[a];
    double t1 = (double(b.hi[a]) - origin[a]) * inv_dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t1 *= 1 + 2 * kGamma3;  // conservative: never lose a hit on the box boundary to rounding
    t_min = t0 > t_min ? t0 : t_min;
    t_max = t1 < t_max ? t1 : t_max;
    if (t_min > t_max) return false;
  }
  return true;
}

bool is_default_test(const geometry::RayTriangleTest& test) {
  return test.method == RayTriangleMethod::Watertight && test.precision == Precision::Double;
}

}  // namespace

Bvh::Bvh(const Scene& scene, int threads, Traversal traversal) : scene_(scene) {
  depth_ = build_bvh(scene, threads, nodes_, prims_);
  if (traversal == Traversal::Fastest && WideBvh::supported() && !prims_.empty())
    wide_ = std::make_shared<const WideBvh>(scene, nodes_, prims_, threads);
}

bool Bvh::uses_wide_path(const geometry::RayTriangleTest& test) const { return wide_ && is_default_test(test); }

std::optional<PrimitiveHit> Bvh::closest(const geometry::Ray& ray, double t_min, double t_max,
                                         const geometry::RayTriangleTest& test, Counters& counters) const {
  if (uses_wide_path(test) && WideBvh::traceable(ray, t_min)) return wide_->closest(ray, t_min, t_max, counters);
  return closest_scalar(ray, t_min, t_max, test, counters);
}

bool Bvh::occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                   Counters& counters) const {
  if (uses_wide_path(test) && WideBvh::traceable(ray, t_min)) return wide_->occluded(ray, t_min, t_max, counters);
  return occluded_scalar(ray, t_min, t_max, test, counters);
}

std::optional<PrimitiveHit> Bvh::closest_scalar(const geometry::Ray& ray, double t_min, double t_max,
                                                const geometry::RayTriangleTest& test, Counters& counters) const {
  glm::dvec3 inv_dir = 1.0 / ray.dir;  // one division per ray, not per box
  bool dir_negative[3] = {inv_dir.x < 0, inv_dir.y < 0, inv_dir.z < 0};
  PrimitiveHit best;
  best.t = t_max;
  bool found = false;
  uint32_t stack[kBvhMaxDepth + 4];
  int top = 0;
  uint32_t node = 0;
  while (true) {
    const BvhNode& n = nodes_[node];
    ++counters.bvh_nodes_visited;
    // Visit a node only if its box is entered before the closest hit so far (<= keeps ties).
    if (ray_box(ray.origin, inv_dir, n.bounds, t_min, best.t * (1 + 2 * kGamma3))) {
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

bool Bvh::occluded_scalar(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                          Counters& counters) const {
  glm::dvec3 inv_dir = 1.0 / ray.dir;
  uint32_t stack[kBvhMaxDepth + 4];
  int top = 0;
  uint32_t node = 0;
  while (true) {
    const BvhNode& n = nodes_[node];
    ++counters.bvh_nodes_visited;
    if (ray_box(ray.origin, inv_dir, n.bounds, t_min, t_max)) {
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
