// The point a loop found visible at a pixel, built the same way by every renderer.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace rastray {

struct SurfaceHit {
  uint32_t prim = 0;  // primitive id (triangle index, or T + sphere index)
  glm::dvec2 bary{0};  // barycentrics (b1, b2) of vertices 1 and 2; b0 = 1 - b1 - b2
  double depth = 0;  // eye-space depth
  glm::vec3 position{0};  // world space
  // The point in double, as computed (a sphere's projected onto the sphere), and a per-axis bound on its
  // distance from the true surface, including the rounding a double ray test started there makes on this
  // surface's own intersection: the shadow ray starts that far off the surface (shadow_ray()).
  glm::dvec3 point{0};
  glm::dvec3 point_error{0};
  glm::vec3 normal{0};  // unit shading normal, facing the viewer
  glm::vec3 geometric_normal{0};  // unit, facing the viewer
  glm::vec2 uv{0};
  int material = 0;
};

// A triangle point from its barycentrics: position, normal and uv interpolated.
SurfaceHit triangle_surface(const Scene& scene, uint32_t tri, glm::dvec2 bary, const glm::dvec3& eye);
// A sphere point: the normal is analytic, uv the spherical angles.
SurfaceHit sphere_surface(const Scene& scene, size_t sphere, const glm::dvec3& point, const glm::dvec3& eye);
// A torus, cylinder or capsule point: `point` projected onto the surface, the analytic normal there, uv the
// angle around the axis and the position along the profile.
SurfaceHit analytic_surface(const Scene& scene, size_t shape, const glm::dvec3& point, const glm::dvec3& eye);

}  // namespace rastray
