#include "common/shading/primitive_hit.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/ray_sphere.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/near_hit_bound.h"
#include "common/shading/rounding_bound.h"

namespace rastray {

std::optional<PrimitiveHit> intersect_primitive(const Scene& scene, const geometry::RayTriangleTest& test,
                                                uint32_t prim, const geometry::Ray& ray, double t_min, double t_max) {
  if (prim < scene.triangles.size()) {
    const Triangle& tri = scene.triangles[prim];
    auto h = test(ray, scene.positions[tri.v[0]], scene.positions[tri.v[1]], scene.positions[tri.v[2]], t_min, t_max);
    if (!h) return std::nullopt;
    return PrimitiveHit{prim, h->t, h->b1, h->b2};
  }
  std::optional<double> t;
  if (const Sphere* s = scene.sphere_of(prim))
    t = geometry::ray_sphere(ray, s->center, s->radius, t_min, t_max);
  else
    t = intersect_shape(*scene.analytic_of(prim), ray, t_min, t_max, test.roots);
  if (!t) return std::nullopt;
  return PrimitiveHit{prim, *t, 0, 0};
}

std::optional<PrimitiveHit> shadow_hit(const Scene& scene, const geometry::RayTriangleTest& test, uint32_t prim,
                                       const geometry::Ray& ray, double t_min, double t_max) {
  if (!ray.near_bounded) return intersect_primitive(scene, test, prim, ray, t_min, t_max);  // the epsilon knob
  if (prim < scene.triangles.size()) {
    // One hit at most: take it, then ask whether its t is beyond the rounding near the origin (pbrt-v4 does
    // the same inside its triangle test). Only a hit pays for the bound.
    auto h = intersect_primitive(scene, test, prim, ray, t_min, t_max);
    if (!h) return std::nullopt;
    const geometry::TrianglePoints p = triangle_points(scene, prim);
    if (!(h->t > triangle_near_bound(ray, p[0], p[1], p[2], test.precision))) return std::nullopt;
    return h;
  }
  // A curved surface can have a root near the origin and the occluding one beyond it (a torus shadowing
  // itself): the bound is where the search starts, so the root finder still finds the far one.
  const double from = std::max(t_min, curved_near_bound(scene, prim, ray, test.roots));
  if (!(from < t_max)) return std::nullopt;
  return intersect_primitive(scene, test, prim, ray, from, t_max);
}

SurfaceHit analytic_or_triangle_surface(const Scene& scene, const PrimitiveHit& hit, const glm::dvec3& point,
                                        const glm::dvec3& eye) {
  if (scene.is_triangle(hit.prim)) return triangle_surface(scene, hit.prim, {hit.b1, hit.b2}, eye);
  const size_t first_analytic = scene.triangles.size() + scene.spheres.size();
  if (hit.prim < first_analytic) return sphere_surface(scene, hit.prim - scene.triangles.size(), point, eye);
  return analytic_surface(scene, hit.prim - first_analytic, point, eye);
}

SurfaceHit surface_at(const Scene& scene, const PrimitiveHit& hit, const geometry::Ray& ray, const CameraFrame& cam) {
  SurfaceHit s = analytic_or_triangle_surface(scene, hit, ray.origin + hit.t * ray.dir, cam.eye);
  s.depth = hit.t * glm::dot(ray.dir, cam.forward);  // eye-space depth: t times the view-axis component
  return s;
}

namespace {
// The point moved off its surface, to the light's side of the geometric normal, by the point's error bound
// seen along the normal, dot(|n|, err): no rounding the bound covers can put it behind its own surface.
// Each coordinate is then stepped one double away from the point so the sum's own rounding cannot undo it.
glm::dvec3 offset_origin(const glm::dvec3& p, const glm::dvec3& normal, const glm::dvec3& err,
                         const glm::dvec3& light) {
  glm::dvec3 n = glm::dot(normal, light - p) >= 0 ? normal : -normal;
  double d = glm::dot(glm::abs(n), err);
  glm::dvec3 o = p + d * n;
  for (int k = 0; k < 3; ++k) {
    if (n[k] > 0) o[k] = std::nextafter(o[k], HUGE_VAL);
    if (n[k] < 0) o[k] = std::nextafter(o[k], -HUGE_VAL);
  }
  return o;
}

// The point's error bound for the ray test the options pick: in float, the same roundings at float's size
// (conservative: the interpolation was in double) plus the origin's own rounding to float.
glm::dvec3 origin_error(const SurfaceHit& hit, const RenderOptions& options) {
  if (options.precision != Precision::Float) return hit.point_error;
  return hit.point_error * (kFloatRoundoff / kDoubleRoundoff) + gamma(2, kFloatRoundoff) * glm::abs(hit.point);
}
}  // namespace

ShadowRay shadow_ray(const SurfaceHit& hit, const PointLight& light, const RenderOptions& options) {
  ShadowRay s;
  s.t_max = 1.0 - 1e-4;
  const glm::dvec3 l(light.position);
  if (options.shadow_offset == ShadowOffset::Bound) {
    // Off the surface by its error bound, so the ray can start at t = 0: nothing between the point and the
    // light is skipped but what lies within that bound (docs/stiff_cases.md, case 15).
    const glm::dvec3 err = origin_error(hit, options);
    glm::dvec3 o = offset_origin(hit.point, glm::dvec3(hit.geometric_normal), err, l);
    s.ray = {o, l - o};
    s.ray.near_bounded = true;
    s.ray.origin_error = err;  // what the point's rounding may be: shadow_hit skips a surface through it by that
    // From t = 0: nothing is skipped but what occludes() finds within a primitive's rounding of the origin
    // (a world-space bound, the same at any distance of the light).
    s.t_min = 0;
    return s;
  }
  // The teaching knob: from the float point, skip t < epsilon (world units) of the way, and nothing else (no
  // bound near the origin: what rounding does there is what the knob shows).
  glm::dvec3 p(hit.position);
  s.ray = {p, l - p};
  double length = glm::length(s.ray.dir);
  double eps = options.shadow_epsilon;
  // Scaled tolerance: float positions carry error proportional to their magnitude (docs/stiff_cases.md, case 15).
  if (options.shadow_epsilon_scaled) eps *= std::max(1.0, std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
  s.t_min = length > 0 ? eps / length : 0;
  return s;
}

}  // namespace rastray

namespace rastray {
bool needs_shadow_test(const Scene& scene, const Features& features, const SurfaceHit& hit, size_t light) {
  const PointLight& l = scene.lights[light];
  if (!features.shadows || !l.casts_shadows) return false;
  return glm::dot(glm::dvec3(hit.normal), glm::dvec3(l.position) - hit.point) > 0;  // from the point in double
}
}  // namespace rastray
