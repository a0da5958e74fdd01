#include "raytrace/bvh.h"

#include <cmath>
#include <limits>
#include <utility>

#include "raytrace/box_test.h"
#include "raytrace/wide_bvh.h"

namespace rastray::raytrace {

namespace {

bool is_default_test(const geometry::RayTriangleTest& test) {
  // The wide path's scalar fallback (ties, analytic surfaces) uses the default test, root finder included.
  return test.method == RayTriangleMethod::Watertight && test.precision == Precision::Double &&
         test.roots == geometry::RootFinding{};
}

}  // namespace

Bvh::Bvh(const Scene& scene, int threads, Traversal traversal, BvhSplit split) : scene_(scene) {
  depth_ = build_bvh(scene, threads, nodes_, prims_, split);
  if (traversal == Traversal::Fastest && WideBvh::supported() && !prims_.empty())
    wide_ = std::make_shared<const WideBvh>(scene, nodes_, prims_, threads);
}

bool Bvh::uses_wide_path(const geometry::RayTriangleTest& test) const { return wide_ && is_default_test(test); }

std::optional<PrimitiveHit> Bvh::closest(const geometry::Ray& ray, double t_min, double t_max,
                                         const geometry::RayTriangleTest& test, Counters& counters) const {
  if (uses_wide_path(test) && WideBvh::traceable(ray, t_min)) return wide_->closest(ray, t_min, t_max, counters);
  return closest_scalar(ray, t_min, t_max, test, counters);
}

void Bvh::closest_packet(const RayPacket& packet, const geometry::RayTriangleTest& test,
                         std::optional<PrimitiveHit>* hits, Counters& counters) const {
  int wide = 0;  // bit per ray: the ones the wide path can take
  for (int r = 0; r < packet.count; ++r)
    if (uses_wide_path(test) && WideBvh::traceable(packet.ray[r], packet.t_min[r]))
      wide |= 1 << r;
    else
      hits[r] = closest_scalar(packet.ray[r], packet.t_min[r], packet.t_max[r], test, counters);
  if (wide) wide_->closest_packet(packet, wide, hits, counters);
}

bool Bvh::occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                   Counters& counters) const {
  if (uses_wide_path(test) && WideBvh::traceable(ray, t_min)) return wide_->occluded(ray, t_min, t_max, counters);
  return occluded_scalar(ray, t_min, t_max, test, counters);
}

std::optional<PrimitiveHit> Bvh::closest_scalar(const geometry::Ray& ray, double t_min, double t_max,
                                                const geometry::RayTriangleTest& test, Counters& counters) const {
  glm::dvec3 inv_dir = 1.0 / ray.dir;  // one division per ray, not per box
  const BoxSlack slack = box_slack(test);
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
    if (ray_box(ray.origin, inv_dir, n.bounds, t_min, best.t * slack.t_scale,
                box_growth(slack, ray.origin, n.bounds))) {
      if (n.count > 0) {
        // Leaf: test its primitives, keep the closest (ties to the lower id).
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          ++counters.intersection_tests;
          // The whole range, then closer(): which hit wins never depends on the order they are found in.
          auto h = intersect_primitive(scene_, test, prims_[i], ray, t_min, t_max);
          if (h && (!found || closer(scene_, test, ray, *h, best))) {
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
  const BoxSlack slack = box_slack(test);
  uint32_t stack[kBvhMaxDepth + 4];
  int top = 0;
  uint32_t node = 0;
  while (true) {
    const BvhNode& n = nodes_[node];
    ++counters.bvh_nodes_visited;
    if (ray_box(ray.origin, inv_dir, n.bounds, t_min, t_max, box_growth(slack, ray.origin, n.bounds))) {
      if (n.count > 0) {
        // Leaf: any hit ends the query.
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          ++counters.intersection_tests;
          if (occludes(scene_, test, prims_[i], ray, t_min, t_max)) return true;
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
