#include "compare/referee.h"

#include <cmath>
#include <limits>
#include <optional>

#include "common/geometry/ray_exact.h"
#include "common/geometry/ray_sphere.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/primitive_hit.h"

namespace rastray {

namespace {

// Where the ray meets the triangle's plane, in double: only for the near/far range and for spheres.
double plane_t(const geometry::Ray& ray, const geometry::TrianglePoints& p) {
  glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  return glm::dot(n, p[0] - ray.origin) / glm::dot(n, ray.dir);
}

// How the ray meets a triangle, exactly: not at all, through its inside, or through its boundary (an
// edge or a vertex exactly), and then whether the tie rule gives it the ray.
struct Crossing {
  bool touches = false;  // meets the closed triangle
  bool on_boundary = false;  // exactly through an edge or a vertex
  bool owns = false;  // the triangle has the ray (inside, or on the boundary with the tie rule)
};
Crossing crossing(const geometry::Ray& ray, const geometry::TrianglePoints& p) {
  const int o[3] = {geometry::ray_edge_orientation(ray.origin, ray.dir, p[2], p[1]),
                    geometry::ray_edge_orientation(ray.origin, ray.dir, p[0], p[2]),
                    geometry::ray_edge_orientation(ray.origin, ray.dir, p[1], p[0])};
  const bool positive = o[0] > 0 || o[1] > 0 || o[2] > 0, negative = o[0] < 0 || o[1] < 0 || o[2] < 0;
  Crossing c;
  if (positive == negative) return c;  // outside an edge, or every side zero (degenerate or edge-on)
  c.touches = true;
  c.on_boundary = o[0] == 0 || o[1] == 0 || o[2] == 0;
  c.owns = !c.on_boundary || geometry::ray_crosses_triangle(ray, p);
  return c;
}

}  // namespace

VisibilityReferee::VisibilityReferee(const Scene& scene, const CameraFrame& cam) : scene_(scene), cam_(cam) {
  // Boxes grown by a relative 1e-9: the slab test rounds, and a ray exactly along a face must still enter.
  auto grown = [](glm::dvec3 lo, glm::dvec3 hi) {
    glm::dvec3 pad = 1e-9 * (glm::abs(lo) + glm::abs(hi) + 1.0);
    return geometry::Box3{lo - pad, hi + pad};
  };
  for (const Triangle& t : scene.triangles) {
    glm::dvec3 a(scene.positions[t.v[0]]), b(scene.positions[t.v[1]]), c(scene.positions[t.v[2]]);
    boxes_.push_back(grown(glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))));
  }
  for (const Sphere& s : scene.spheres) boxes_.push_back(grown(glm::dvec3(s.center) - double(s.radius),
                                                               glm::dvec3(s.center) + double(s.radius)));
  for (const AnalyticShape& s : scene.analytic) {
    geometry::Box3 box = shape_box(s);
    boxes_.push_back(grown(box.lo, box.hi));
  }
}

ExactHit VisibilityReferee::first_hit(int x, int y) const {
  // Named, not a structured binding: the lambda below captures the ray (clang refuses to capture a binding).
  const PrimaryRay pixel = primary_ray(cam_, x, y);
  const geometry::Ray& ray = pixel.ray;
  const double t_min = pixel.t_min, t_max = pixel.t_max;
  const glm::dvec3 inv = 1.0 / ray.dir;
  const uint32_t triangles = uint32_t(scene_.triangles.size());
  ExactHit best;
  double best_t = std::numeric_limits<double>::infinity();
  bool best_on_boundary = false;
  double nearest_touch = std::numeric_limits<double>::infinity();  // boundary hits the tie rule gave away
  // Does a hit at t on primitive prim (points p for a triangle) come before the best so far? Two triangles
  // in the exact order of their planes; equal planes a depth tie, to the lower id.
  auto before_best = [&](uint32_t prim, double t, const geometry::TrianglePoints* p, bool& tied) {
    tied = false;
    if (best.prim == kNoPrim) return true;
    if (p && best.prim < triangles) {
      int order = geometry::compare_plane_hits(ray, *p, triangle_points(scene_, best.prim));
      tied = order == 0;
      return order < 0 || (tied && prim < best.prim);
    }
    return t < best_t || (t == best_t && prim < best.prim);
  };
  for (uint32_t prim = 0; prim < boxes_.size(); ++prim) {
    if (!geometry::ray_box(ray, inv, boxes_[prim], t_min, t_max)) continue;
    double t;
    bool on_boundary = false, tied = false;
    std::optional<geometry::TrianglePoints> p;
    if (prim < triangles) {
      p = triangle_points(scene_, prim);
      Crossing c = crossing(ray, *p);
      if (!c.touches) continue;
      t = plane_t(ray, *p);
      if (!(t > t_min && t < t_max)) continue;
      if (!c.owns) {
        nearest_touch = std::min(nearest_touch, t);
        continue;
      }
      on_boundary = c.on_boundary;
    } else {
      std::optional<double> hit = analytic_hit(prim, ray, t_min, t_max);
      if (!hit) continue;
      t = *hit;
    }
    if (before_best(prim, t, p ? &*p : nullptr, tied)) {
      best.depth_tie = tied;
      best.prim = prim;
      best_t = t;
      best_on_boundary = on_boundary;
    } else if (tied) {
      best.depth_tie = true;
    }
  }
  // An edge tie: the winner has the ray only by the tie rule, or a triangle the rule gave the ray away from
  // lies in front of it (or nothing else is hit).
  const bool touched = nearest_touch < std::numeric_limits<double>::infinity();
  best.edge_tie = best_on_boundary || (touched && nearest_touch <= best_t * (1 + geometry::kDepthTieRelative));
  return best;
}

bool VisibilityReferee::covers(uint32_t prim, int x, int y) const {
  const auto [ray, t_min, t_max] = primary_ray(cam_, x, y);
  if (prim >= scene_.triangles.size()) return analytic_hit(prim, ray, t_min, t_max).has_value();
  const geometry::TrianglePoints p = triangle_points(scene_, prim);
  const double t = plane_t(ray, p);
  return crossing(ray, p).touches && t > t_min && t < t_max;
}

std::optional<double> VisibilityReferee::analytic_hit(uint32_t prim, const geometry::Ray& ray, double t_min,
                                                     double t_max) const {
  if (const Sphere* s = scene_.sphere_of(prim)) return geometry::ray_sphere(ray, s->center, s->radius, t_min, t_max);
  return intersect_shape_reference(*scene_.analytic_of(prim), ray, t_min, t_max);
}

Verdict VisibilityReferee::judge(int x, int y, uint32_t left, uint32_t right) const {
  ExactHit truth = first_hit(x, y);
  if (truth.tie()) return Verdict::Tie;
  if (left == truth.prim) return Verdict::LeftRight;
  if (right == truth.prim) return Verdict::RightRight;
  return Verdict::BothWrong;
}

}  // namespace rastray
