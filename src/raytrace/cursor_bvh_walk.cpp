#include "raytrace/cursor_bvh_walk.h"

#include <cmath>
#include <limits>
#include <utility>

#include "raytrace/box_test.h"

namespace rastray::raytrace {

void BvhWalk::start(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test) {
  ray_ = ray;
  test_ = test;
  inv_dir_ = 1.0 / ray.dir;
  t_min_ = t_min;
  t_max_ = t_max;
  best_.reset();
  stack_.clear();
  node_ = 0;
  done_ = bvh_.prims().empty();  // no primitives, no hierarchy to walk
}

const BvhWalk::Visit& BvhWalk::step(Counters& counters) {
  const BvhNode& n = bvh_.nodes()[node_];
  ++counters.bvh_nodes_visited;
  visit_ = Visit{node_, false, n.count > 0, {}};
  // A node is entered only if its box starts before the closest hit so far (with the same slack as bvh.cpp).
  const BoxSlack slack = box_slack(test_);
  double limit = best_ ? best_->t : t_max_;
  visit_.entered =
      ray_box(ray_.origin, inv_dir_, n.bounds, t_min_, limit * slack.t_scale, box_growth(slack, ray_.origin, n.bounds));
  if (visit_.entered && n.count > 0) {
    for (uint32_t i = n.first; i < n.first + n.count; ++i) {
      ++counters.intersection_tests;
      uint32_t prim = bvh_.prims()[i];
      // The whole range, then closer(), as bvh.cpp: the winner does not depend on the order of the tests.
      auto h = intersect_primitive(scene_, test_, prim, ray_, t_min_, t_max_);
      bool wins = h && (!best_ || closer(scene_, test_, ray_, *h, *best_));
      if (wins) best_ = h;
      visit_.tests.push_back({prim, h, wins});
    }
  } else if (visit_.entered) {
    // Inner node: the far child waits on the stack, the near one (by the ray's sign on the split axis) is next.
    uint32_t near_child = node_ + 1, far_child = n.first;
    if (inv_dir_[n.axis] < 0) std::swap(near_child, far_child);
    stack_.push_back(far_child);
    node_ = near_child;
    return visit_;
  }
  if (stack_.empty()) {
    done_ = true;
  } else {
    node_ = stack_.back();
    stack_.pop_back();
  }
  return visit_;
}

}  // namespace rastray::raytrace
