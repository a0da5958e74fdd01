// What a shadow ray skips (docs/stiff_cases.md, cases 15 and 16): it starts off its surface by the point's
// error bound, and a primitive's hit counts unless it lies within that primitive's rounding of the origin
// (shadow_hit, near_hit_bound.h). That is a world-space distance: moving the light away must not widen it.
// It used to be 1e-9 of the way, 0.14 units with the light 1.4e8 away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/scene/load/scene_loader.h"
#include "common/shading/near_hit_bound.h"
#include "common/shading/primitive_hit.h"

namespace rastray {
namespace {

// A floor (y = 0) and a wall standing on it (z = 0, x in [-2, 2], y in [0, 2]), both quads (two triangles).
Scene wall_and_floor() {
  return parse_scene_json(R"({"meshes": [
    {"shape": "quad", "corner": [-4, 0, 4], "u": [8, 0, 0], "v": [0, 0, -8]},
    {"shape": "quad", "corner": [-2, 0, 0], "u": [4, 0, 0], "v": [0, 2, 0]}],
    "lights": [{"position": [0, 1, -1]}], "camera": {"eye": [0, 1, 3], "target": [0, 0, 0]}})",
                          ".", "t.json");
}

// The floor's surface at (x, 0, z), as a loop finds it: a ray straight down, the watertight test, the surface.
SurfaceHit floor_at(const Scene& s, double x, double z) {
  const geometry::Ray down{{x, 1, z}, {0, -1, 0}};
  const geometry::RayTriangleTest test;
  for (uint32_t p = 0; p < 2; ++p)
    if (auto h = intersect_primitive(s, test, p, down, 0, INFINITY))
      return analytic_or_triangle_surface(s, *h, down.origin + h->t * down.dir, glm::dvec3(0, 1, 3));
  ADD_FAILURE() << "no floor at " << x << ", " << z;
  return {};
}

bool blocked(const Scene& s, const ShadowRay& r) {
  const geometry::RayTriangleTest test;
  for (uint32_t p = 0; p < s.primitive_count(); ++p)
    if (occludes(s, test, p, r.ray, r.t_min, r.t_max)) return true;
  return false;
}

// The light behind the wall, up 56 degrees, from 10 to 1.44e8 units away: floor points 1e-6 to 0.5 in front
// of the wall's foot are in its shadow (their rays cross the wall below 0.75), at every distance.
TEST(ShadowRayBound, NoOccluderSkippedAtAnyLightDistance) {
  Scene s = wall_and_floor();
  for (double distance : {10.0, 1e4, 1e6, 1.44e8}) {
    s.lights[0].position = glm::vec3(glm::dvec3(0, 0.832, -0.555) * distance);
    for (double z : {1e-6, 1e-4, 1e-2, 0.08, 0.5}) {
      const SurfaceHit at = floor_at(s, 0.3, z);
      EXPECT_TRUE(blocked(s, shadow_ray(at, s.lights[0], RenderOptions{})))
          << "light at " << distance << ", floor point " << z << " in front of the wall";
    }
  }
}

// What is skipped instead: the wall's rounding bound near a floor point at its foot, in world units (t times
// the ray's length). It is rounding-sized and does not grow with the light's distance. The figures are the
// ones docs/stiff_cases.md states.
TEST(ShadowRayBound, TheSkippedDistanceIsRoundingAndIndependentOfTheLight) {
  Scene s = wall_and_floor();
  const glm::dvec3 w0(s.positions[s.triangles[2].v[0]]), w1(s.positions[s.triangles[2].v[1]]),
      w2(s.positions[s.triangles[2].v[2]]);
  double nearest = INFINITY, farthest = 0;
  for (double distance : {10.0, 1e4, 1e6, 1.44e8}) {
    s.lights[0].position = glm::vec3(glm::dvec3(0, 0.832, -0.555) * distance);
    const ShadowRay r = shadow_ray(floor_at(s, 0.3, 0.01), s.lights[0], RenderOptions{});
    const double skipped = triangle_near_bound(r.ray, w0, w1, w2, Precision::Double) * glm::length(r.ray.dir);
    std::printf("light at %.3g: the wall's hit counts beyond %.3g units from the floor point\n", distance, skipped);
    nearest = std::min(nearest, skipped);
    farthest = std::max(farthest, skipped);
  }
  EXPECT_LT(farthest, 1e-13);  // 1e-9 of the way was 1.4e-8 at 10 units and 0.14 at 1.44e8
  EXPECT_LT(farthest, 2 * nearest);  // the same at every distance, but for the direction's own rounding
}

// A point on the floor exactly on the wall's foot, the light in front of the wall: the ray leaves the wall,
// whose plane passes through the origin; its t near 0 is rounding (the bound rejects it), so the point is lit.
// And the own quad's other half, in the floor's plane, never blocks a grazing ray.
TEST(ShadowRayBound, SurfacesThroughTheOriginDoNotBlock) {
  Scene s = wall_and_floor();
  for (double elevation : {1e-4, 1e-2, 0.3, 1.2}) {
    s.lights[0].position = glm::vec3(0.7f, float(5 * std::sin(elevation)), float(5 * std::cos(elevation)));
    for (double x : {-1.7, -0.31, 0.0, 0.45, 1.9}) {
      EXPECT_FALSE(blocked(s, shadow_ray(floor_at(s, x, 0.0), s.lights[0], RenderOptions{})))
          << "foot of the wall at x " << x << ", elevation " << elevation;
      for (double z : {3.9, 1.3, 0.51})
        EXPECT_FALSE(blocked(s, shadow_ray(floor_at(s, x, z), s.lights[0], RenderOptions{})))
            << "floor at " << x << ", " << z << ", elevation " << elevation;
    }
  }
}

}  // namespace
}  // namespace rastray
