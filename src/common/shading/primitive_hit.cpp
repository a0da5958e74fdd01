#include "common/shading/primitive_hit.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/ray_sphere.h"

namespace rastray {

std::optional<PrimitiveHit> intersect_primitive(const Scene& scene, const geometry::RayTriangleTest& test,
                                                uint32_t prim, const geometry::Ray& ray, double t_min, double t_max) {
  if (prim < scene.triangles.size()) {
    const Triangle& tri = scene.triangles[prim];
    auto h = test(ray, scene.positions[tri.v[0]], scene.positions[tri.v[1]], scene.positions[tri.v[2]], t_min, t_max);
    if (!h) return std::nullopt;
    return PrimitiveHit{prim, h->t, h->b1, h->b2};
  }
  const Sphere& s = scene.spheres[prim - scene.triangles.size()];
  auto t = geometry::ray_sphere(ray, s.center, s.radius, t_min, t_max);
  if (!t) return std::nullopt;
  return PrimitiveHit{prim, *t, 0, 0};
}

SurfaceHit surface_at(const Scene& scene, const PrimitiveHit& hit, const geometry::Ray& ray, const CameraFrame& cam) {
  SurfaceHit s = hit.prim < scene.triangles.size()
                     ? triangle_surface(scene, hit.prim, {hit.b1, hit.b2}, cam.eye)
                     : sphere_surface(scene, hit.prim - scene.triangles.size(), ray.origin + hit.t * ray.dir, cam.eye);
  s.depth = hit.t * glm::dot(ray.dir, cam.forward);  // eye-space depth: t times the view-axis component
  return s;
}

ShadowRay shadow_ray(const SurfaceHit& hit, const PointLight& light, const RenderOptions& options) {
  ShadowRay s;
  glm::dvec3 p(hit.position);
  s.ray = {p, glm::dvec3(light.position) - p};
  double length = glm::length(s.ray.dir);
  double eps = options.shadow_epsilon;
  // Scaled tolerance: float positions carry error proportional to their magnitude (docs/stiff_cases.md, case 15).
  if (options.shadow_epsilon_scaled) eps *= std::max(1.0, std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
  s.t_min = length > 0 ? eps / length : 0;
  s.t_max = 1.0 - 1e-4;
  return s;
}

}  // namespace rastray

namespace rastray {
bool needs_shadow_test(const Scene& scene, const Features& features, const SurfaceHit& hit, size_t light) {
  const PointLight& l = scene.lights[light];
  if (!features.shadows || !l.casts_shadows) return false;
  return glm::dot(hit.normal, l.position - hit.position) > 0;
}
}  // namespace rastray
