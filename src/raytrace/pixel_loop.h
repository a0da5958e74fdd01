// The raycaster's loop body, shared by the naive and the BVH raycaster: one pixel, closest hit,
// shadow rays, shading. `Accel` answers closest() and occluded() (all primitives, or the BVH).
#pragma once
#include <vector>

#include "common/camera.h"
#include "common/framebuffer.h"
#include "common/primitive_hit.h"
#include "common/shading.h"

namespace rastray::raytrace {

template <class Accel>
void trace_pixel(const Scene& scene, const Features& features, const CameraFrame& cam, const Accel& accel,
                 const RenderOptions& options, int x, int y, FrameBuffer& frame, Counters& counters,
                 std::vector<float>& visible) {
  geometry::RayTriangleTest test{options.ray_triangle, options.precision};
  geometry::Ray ray = camera_ray(cam, x, y);
  double forward = glm::dot(ray.dir, cam.forward);  // t * forward = eye depth; clip at near and far
  auto hit = accel.closest(ray, cam.near_plane / forward, cam.far_plane / forward, test, counters);
  if (!hit) return;
  SurfaceHit surface = surface_at(scene, *hit, ray, cam);
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    visible[l] = 1.0f;
    if (!needs_shadow_test(scene, features, surface, l)) continue;
    ShadowRay s = shadow_ray(surface, scene.lights[l], options);
    ++counters.shadow_rays;
    if (accel.occluded(s.ray, s.t_min, s.t_max, test, counters)) visible[l] = 0.0f;
  }
  size_t i = frame.index(x, y);
  frame.color[i] = shade(scene, surface, cam.eye, visible, options.texture_filter);
  frame.depth[i] = float(surface.depth);
  frame.prim[i] = hit->prim;
}

}  // namespace rastray::raytrace
