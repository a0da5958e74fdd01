// Scenes for the micro-benchmarks: a UV sphere of about N triangles framed as a bare mesh, and random rays
// and triangles with a known share of hits.
#pragma once
#include <cmath>
#include <glm/glm.hpp>
#include <random>
#include <vector>

#include "common/geometry/ray.h"
#include "common/scene/load/scene_loader.h"
#include "common/scene/scene.h"
#include "common/scene/scene_builder.h"
#include "common/scene/shapes.h"

namespace rastray::bench {

inline Scene sphere_mesh(size_t triangles, int width = 1024, int height = 1024) {
  Scene scene;
  scene.materials.push_back(Material{});
  int s = std::max(4, int(std::lround(1 + std::sqrt(1.0 + double(triangles)))));  // s^2 - 2s triangles
  append_mesh(scene, shapes::uv_sphere(glm::dvec3(0), 1.0, s), glm::dmat4(1.0), 0);
  finish_scene(scene);
  frame_bare_mesh(scene, width, height);
  return scene;
}

// A triangle near the origin and a ray toward a random point near it: about an eighth hit.
struct RayAndTriangle {
  geometry::Ray ray;
  glm::dvec3 p0, p1, p2;
};

inline std::vector<RayAndTriangle> random_pairs(size_t n, uint32_t seed = 1) {
  std::mt19937 rng(seed);
  auto u = [&] { return double(rng()) / 4294967296.0 * 2 - 1; };
  std::vector<RayAndTriangle> out;
  for (size_t i = 0; i < n; ++i) {
    RayAndTriangle r;
    // Float vertices, as scene positions are.
    r.p0 = glm::dvec3(glm::vec3(u(), u(), u()));
    r.p1 = glm::dvec3(glm::vec3(r.p0 + glm::dvec3(u(), u(), u())));
    r.p2 = glm::dvec3(glm::vec3(r.p0 + glm::dvec3(u(), u(), u())));
    glm::dvec3 target = (r.p0 + r.p1 + r.p2) / 3.0 + 0.6 * glm::dvec3(u(), u(), u());
    r.ray.origin = glm::dvec3(u(), u(), 5.0);
    r.ray.dir = target - r.ray.origin;
    out.push_back(r);
  }
  return out;
}

}  // namespace rastray::bench
