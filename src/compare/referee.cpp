#include "compare/referee.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry/ray_exact.h"
#include "common/geometry/ray_sphere.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/primitive_hit.h"

namespace rastray {

namespace {

// Where the ray meets the triangle's plane, in double: for the order of hits far apart, the near and far
// range and the exact depth of a triangle (its relative error is a few double roundings, cosine permitting).
double plane_t(const geometry::Ray& ray, const geometry::TrianglePoints& p) {
  glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  return glm::dot(n, p[0] - ray.origin) / glm::dot(n, ray.dir);
}

// How the ray meets a triangle, exactly: not at all, through its inside, or through its boundary (an
// edge or a vertex exactly).
struct Crossing {
  bool touches = false;  // meets the closed triangle
  bool on_boundary = false;  // exactly through an edge or a vertex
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
  return c;
}

double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// The ray with its tie directions replaced: turned infinitesimally along `first` (then `second`) where it
// passes exactly through an edge.
geometry::Ray turned(const geometry::Ray& ray, const glm::dvec3& first, const glm::dvec3& second) {
  geometry::Ray r = ray;
  r.tie_first = first;
  r.tie_second = second;
  return r;
}

}  // namespace

bool ExactHit::is_candidate(uint32_t p) const {
  return std::find(candidates.begin(), candidates.end(), p) != candidates.end();
}

Verdict verdict_of(const ExactHit& truth, uint32_t left, uint32_t right) {
  const bool l = truth.is_candidate(left), r = truth.is_candidate(right);
  if (truth.tie() && l && r) return Verdict::Tie;
  if (l) return Verdict::LeftRight;
  if (r) return Verdict::RightRight;
  return Verdict::BothWrong;
}

// A primitive the ray meets: where, whether exactly through a triangle's boundary, and the triangle's points.
struct VisibilityReferee::Touch {
  uint32_t prim;
  double t;
  bool boundary;
  geometry::TrianglePoints points;
};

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
  for (const Sphere& s : scene.spheres)
    boxes_.push_back(grown(glm::dvec3(s.center) - double(s.radius), glm::dvec3(s.center) + double(s.radius)));
  for (const AnalyticShape& s : scene.analytic) {
    geometry::Box3 box = shape_box(s);
    boxes_.push_back(grown(box.lo, box.hi));
  }
}

// Is a before b along the ray? Two triangles too close to call in the exact order of their planes, others by
// t; `order` is set to 0 where they are at exactly the same point (then the lower id comes first).
bool VisibilityReferee::in_front(const geometry::Ray& ray, const Touch& a, const Touch& b, int* order) const {
  const uint32_t triangles = uint32_t(scene_.triangles.size());
  int s;
  if (a.prim < triangles && b.prim < triangles && geometry::depths_too_close(a.t, b.t))
    s = geometry::compare_plane_hits(ray, a.points, b.points);
  else
    s = a.t < b.t ? -1 : a.t > b.t ? 1 : 0;
  if (order) *order = s;
  return s < 0 || (s == 0 && a.prim < b.prim);
}

bool VisibilityReferee::at_same_point(const geometry::Ray& ray, const Touch& a, const Touch& b) const {
  int order = 0;
  in_front(ray, a, b, &order);
  return order == 0;
}

std::vector<VisibilityReferee::Touch> VisibilityReferee::touches(const geometry::Ray& ray, double t_min,
                                                                 double t_max) const {
  const glm::dvec3 inv = 1.0 / ray.dir;
  const uint32_t triangles = uint32_t(scene_.triangles.size());
  std::vector<Touch> all;
  for (uint32_t prim = 0; prim < boxes_.size(); ++prim) {
    if (!geometry::ray_box(ray, inv, boxes_[prim], t_min, t_max)) continue;
    if (prim < triangles) {
      const geometry::TrianglePoints p = triangle_points(scene_, prim);
      const Crossing c = crossing(ray, p);
      const double t = c.touches ? plane_t(ray, p) : 0;
      if (c.touches && t > t_min && t < t_max) all.push_back({prim, t, c.on_boundary, p});
    } else if (std::optional<double> t = analytic_hit(prim, ray, t_min, t_max)) {
      all.push_back({prim, *t, false, {}});
    }
  }
  // Front to back (an insertion sort: a few entries, and no strict weak order is needed of the comparison).
  for (size_t i = 1; i < all.size(); ++i)
    for (size_t j = i; j > 0 && in_front(ray, all[j], all[j - 1], nullptr); --j) std::swap(all[j], all[j - 1]);
  return all;
}

ExactHit VisibilityReferee::first_hit(int x, int y) const {
  const PrimaryRay pixel = primary_ray(cam_, x, y);
  const geometry::Ray& ray = pixel.ray;
  const std::vector<Touch> all = touches(ray, pixel.t_min, pixel.t_max);
  // The ray as the loops' tie rule turns it, then turned along both tie directions both ways, and toward and
  // away from every triangle whose boundary it passes in front of the first triangle it passes inside.
  std::vector<geometry::Ray> variants = {
      ray, turned(ray, ray.tie_first, ray.tie_second), turned(ray, -ray.tie_first, ray.tie_second),
      turned(ray, ray.tie_second, ray.tie_first), turned(ray, -ray.tie_second, ray.tie_first)};
  const auto inside = std::find_if(all.begin(), all.end(), [](const Touch& t) { return !t.boundary; });
  for (auto it = all.begin(); it != all.end(); ++it) {
    if (it > inside && !at_same_point(ray, *inside, *it)) break;
    if (!it->boundary) continue;
    const glm::dvec3 toward = (it->points[0] + it->points[1] + it->points[2]) / 3.0 - ray.origin;
    variants.push_back(turned(ray, toward, ray.tie_first));
    variants.push_back(turned(ray, -toward, ray.tie_first));
  }
  ExactHit hit;
  std::vector<uint32_t> winners;
  for (size_t v = 0; v < variants.size(); ++v) {
    // The first primitive this variant passes, and every one whose plane meets it at exactly that point.
    const Touch* first = nullptr;
    for (const Touch& t : all) {
      if (t.boundary && !geometry::ray_crosses_triangle(variants[v], t.points)) continue;
      if (first && !at_same_point(ray, *first, t)) break;  // front to back: the rest are behind it
      hit.depth_tie = hit.depth_tie || first;
      if (!first) first = &t;
      hit.candidates.push_back(t.prim);
    }
    winners.push_back(first ? first->prim : kNoPrim);
    if (!first) hit.candidates.push_back(kNoPrim);
  }
  hit.prim = winners[0];
  std::sort(winners.begin(), winners.end());
  hit.edge_tie = winners.front() != winners.back();
  std::sort(hit.candidates.begin(), hit.candidates.end());
  hit.candidates.erase(std::unique(hit.candidates.begin(), hit.candidates.end()), hit.candidates.end());
  return hit;
}

bool VisibilityReferee::covers(uint32_t prim, int x, int y) const {
  const auto [ray, t_min, t_max] = primary_ray(cam_, x, y);
  if (prim >= scene_.triangles.size()) return analytic_hit(prim, ray, t_min, t_max).has_value();
  const geometry::TrianglePoints p = triangle_points(scene_, prim);
  const double t = plane_t(ray, p);
  return crossing(ray, p).touches && t > t_min && t < t_max;
}

std::optional<ExactDepth> VisibilityReferee::exact_depth(uint32_t prim, int x, int y) const {
  if (prim >= boxes_.size()) return std::nullopt;
  const auto [ray, t_min, t_max] = primary_ray(cam_, x, y);
  double t;
  glm::dvec3 normal;
  if (prim < scene_.triangles.size()) {
    const geometry::TrianglePoints p = triangle_points(scene_, prim);
    t = plane_t(ray, p);
    normal = glm::cross(p[1] - p[0], p[2] - p[0]);
  } else {
    std::optional<double> hit = analytic_hit(prim, ray, t_min, t_max);
    if (!hit) return std::nullopt;
    t = *hit;
    const glm::dvec3 point = ray.origin + t * ray.dir;
    const Sphere* s = scene_.sphere_of(prim);
    normal = s ? point - glm::dvec3(s->center) : shape_normal(*scene_.analytic_of(prim), point);
  }
  ExactDepth e;
  e.depth = t * glm::dot(ray.dir, cam_.forward);
  e.cosine = std::abs(glm::dot(glm::normalize(normal), glm::normalize(ray.dir)));
  e.magnitude = std::max(max_abs(ray.origin + t * ray.dir), max_abs(ray.origin));
  e.extent = max_abs(boxes_[prim].hi - boxes_[prim].lo);
  e.distance = t * glm::length(ray.dir);
  return e;
}

std::optional<double> VisibilityReferee::analytic_hit(uint32_t prim, const geometry::Ray& ray, double t_min,
                                                      double t_max) const {
  if (const Sphere* s = scene_.sphere_of(prim)) return geometry::ray_sphere(ray, s->center, s->radius, t_min, t_max);
  return intersect_shape_reference(*scene_.analytic_of(prim), ray, t_min, t_max);
}

Verdict VisibilityReferee::judge(int x, int y, uint32_t left, uint32_t right) const {
  return verdict_of(first_hit(x, y), left, right);
}

}  // namespace rastray
