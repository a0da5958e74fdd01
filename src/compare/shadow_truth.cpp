#include "compare/shadow_truth.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/ray_triangle.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/primitive_hit.h"

namespace rastray {

ShadowTruth::ShadowTruth(const Scene& scene) : scene_(scene) {
  for (const Triangle& t : scene.triangles) {
    glm::dvec3 a(scene.positions[t.v[0]]), b(scene.positions[t.v[1]]), c(scene.positions[t.v[2]]);
    boxes_.push_back({glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))});
  }
  for (const Sphere& s : scene.spheres) {
    glm::dvec3 c(s.center), r(s.radius);
    boxes_.push_back({c - r, c + r});
  }
  for (const AnalyticShape& s : scene.analytic) {  // grown as the referee's: the slab test rounds
    geometry::Box3 box = shape_box(s);
    glm::dvec3 pad = 1e-9 * (glm::abs(box.lo) + glm::abs(box.hi) + 1.0);
    boxes_.push_back({box.lo - pad, box.hi + pad});
  }
}

std::optional<glm::dvec3> ShadowTruth::point_on(const CameraFrame& cam, uint32_t prim, double px, double py,
                                                bool plane) const {
  geometry::Ray ray{cam.eye, cam.direction(px, py)};
  if (plane && prim < scene_.triangles.size()) {
    // The triangle's plane: n . (o + t d - a) = 0.
    const Triangle& tri = scene_.triangles[prim];
    glm::dvec3 a(scene_.positions[tri.v[0]]), b(scene_.positions[tri.v[1]]), c(scene_.positions[tri.v[2]]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    double den = glm::dot(n, ray.dir);
    if (den == 0) return std::nullopt;
    double t = glm::dot(n, a - ray.origin) / den;
    if (!(t > 0)) return std::nullopt;
    return ray.origin + t * ray.dir;
  }
  geometry::RayTriangleTest test{RayTriangleMethod::Watertight, Precision::Double};
  std::optional<PrimitiveHit> hit = intersect_primitive(scene_, test, prim, ray, 0, INFINITY);
  if (!hit) return std::nullopt;
  return ray.origin + hit->t * ray.dir;
}

bool ShadowTruth::blocked(const SurfaceHit& at, size_t light) const {
  // The default options: the bound offset in double, the watertight test, the torus's isolating root finder.
  const RenderOptions exact;
  const ShadowRay s = shadow_ray(at, scene_.lights[light], exact);
  const geometry::RayTriangleTest test{RayTriangleMethod::Watertight, Precision::Double};
  const glm::dvec3 inv = 1.0 / s.ray.dir;
  for (uint32_t prim = 0; prim < boxes_.size(); ++prim) {
    if (prim == at.prim && scene_.is_triangle(prim)) continue;  // a plane cannot shadow itself
    if (!geometry::ray_box(s.ray, inv, boxes_[prim], s.t_min, s.t_max)) continue;
    if (occludes(scene_, test, prim, s.ray, s.t_min, s.t_max)) return true;
  }
  return false;
}

}  // namespace rastray
