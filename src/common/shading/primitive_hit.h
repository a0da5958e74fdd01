// The intersection and shadow-ray code both loop orders share: one primitive against one ray,
// the surface a hit describes, and the shadow ray from a visible point to a light.
#pragma once
#include <optional>

#include "common/geometry/ray.h"
#include "common/geometry/ray_exact.h"
#include "common/geometry/ray_triangle.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/shading/surface.h"

namespace rastray {

struct PrimitiveHit {
  uint32_t prim = kNoPrimitive;
  double t = 0;
  double b1 = 0, b2 = 0;  // barycentrics for triangles; unused for spheres
  static constexpr uint32_t kNoPrimitive = 0xFFFFFFFFu;
};

// Does hit h come before `best` on the ray? The smaller t, where the two t are far enough apart for their
// rounding not to matter (ray_exact.h, depths_too_close). Closer than that: two triangles in the exact order
// of their planes along the ray, and exactly equal planes to the lower primitive id, in every loop, so ties
// are decided the same way whatever the order of the tests (a sphere: its rounded t, equal to the lower id).
bool closer_exact(const Scene& scene, const geometry::Ray& ray, const PrimitiveHit& h, const PrimitiveHit& best);
// Triangle `prim`'s three vertices in double (the float positions, exactly), for the exact decisions.
geometry::TrianglePoints triangle_points(const Scene& scene, uint32_t prim);
// Only for a test with exact_ties(); the others compare their rounded t (equal t: the lower id).
inline bool closer(const Scene& scene, const geometry::RayTriangleTest& test, const geometry::Ray& ray,
                   const PrimitiveHit& h, const PrimitiveHit& best) {
  if (test.exact_ties() && geometry::depths_too_close(h.t, best.t)) return closer_exact(scene, ray, h, best);
  return h.t < best.t || (h.t == best.t && h.prim < best.prim);
}

// Primitive `prim` (triangle, sphere or analytic shape) against the ray, within (t_min, t_max).
std::optional<PrimitiveHit> intersect_primitive(const Scene& scene, const geometry::RayTriangleTest& test,
                                                uint32_t prim, const geometry::Ray& ray, double t_min, double t_max);
// Primitive `prim`'s hit on a shadow ray within (t_min, t_max), if it blocks the ray: for a ray from a surface
// point (ray.near_bounded), a hit counts only beyond the primitive's near-origin bound (near_hit_bound.h),
// since nearer than that its t may be the rounding of a surface through the origin. Every loop's shadow query
// asks this, so they all skip the same.
std::optional<PrimitiveHit> shadow_hit(const Scene& scene, const geometry::RayTriangleTest& test, uint32_t prim,
                                       const geometry::Ray& ray, double t_min, double t_max);
inline bool occludes(const Scene& scene, const geometry::RayTriangleTest& test, uint32_t prim, const geometry::Ray& ray,
                     double t_min, double t_max) {
  return shadow_hit(scene, test, prim, ray, t_min, t_max).has_value();
}

// The surface of the hit primitive at `point`: a triangle's at its barycentrics, a sphere's or analytic shape's
// at the point projected onto it. Depth is left 0.
SurfaceHit analytic_or_triangle_surface(const Scene& scene, const PrimitiveHit& hit, const glm::dvec3& point,
                                        const glm::dvec3& eye);
// The surface at a ray hit; depth is eye-space depth.
SurfaceHit surface_at(const Scene& scene, const PrimitiveHit& hit, const geometry::Ray& ray, const CameraFrame& cam);

// The shadow ray from a visible point toward light `light`: origin off the surface, direction to the light
// (unnormalized), t in (t_min, t_max) with t_max = 1 - 1e-4 so the light itself never occludes. With the
// bound offset (the default) t_min is 0: what is skipped near the origin is decided per primitive, by a
// world-space bound on its test's rounding there (occludes(), near_hit_bound.h), not by a fraction of the way.
struct ShadowRay {
  geometry::Ray ray;
  double t_min = 0, t_max = 1;
};
ShadowRay shadow_ray(const SurfaceHit& hit, const PointLight& light, const RenderOptions& options);

// The ray through the centre of pixel (x, y).
// Its tie rule nudges the sample right and down on the screen, as the rasterizer's top-left rule does.
inline geometry::Ray camera_ray(const CameraFrame& cam, int x, int y) {
  return {cam.eye, cam.pixel_direction(x, y), cam.right, -cam.up};
}

// The same ray and its t range: the near and far planes (every loop that traces camera rays, and the referee).
struct PrimaryRay {
  geometry::Ray ray;
  double t_min = 0, t_max = 0;
};
inline PrimaryRay primary_ray(const CameraFrame& cam, int x, int y) {
  geometry::Ray ray = camera_ray(cam, x, y);
  double forward = glm::dot(ray.dir, cam.forward);  // t * forward = eye depth; clip at near and far
  return {ray, cam.near_plane / forward, cam.far_plane / forward};
}

}  // namespace rastray

namespace rastray {
// Does light `i` need a shadow test at this point? Not when the scene has no shadows, the light casts
// none, or the point faces away from it (it gets no light either way): the work a scene does not need.
bool needs_shadow_test(const Scene& scene, const Features& features, const SurfaceHit& hit, size_t light);
}  // namespace rastray
