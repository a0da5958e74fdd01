#include "cli/bench/rays.h"

namespace rastray::bench {

std::vector<ShadowRay> visible_shadow_rays(const Scene& scene, const raytrace::Bvh& bvh, const RenderOptions& options) {
  const CameraFrame cam(scene.camera);
  const Features features = scene.features();
  const geometry::RayTriangleTest test{options.ray_triangle, options.precision, options.roots};
  Counters counters;
  std::vector<ShadowRay> rays;
  for (int y = 0; y < scene.camera.height; ++y)
    for (int x = 0; x < scene.camera.width; ++x) {
      geometry::Ray ray = camera_ray(cam, x, y);
      double forward = glm::dot(ray.dir, cam.forward);
      auto hit = bvh.closest(ray, cam.near_plane / forward, cam.far_plane / forward, test, counters);
      if (!hit) continue;
      SurfaceHit surface = surface_at(scene, *hit, ray, cam);
      for (size_t l = 0; l < scene.lights.size(); ++l)
        if (needs_shadow_test(scene, features, surface, l))
          rays.push_back(shadow_ray(surface, scene.lights[l], options));
    }
  return rays;
}

}  // namespace rastray::bench
