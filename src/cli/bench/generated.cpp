#include "cli/bench/generated.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "common/scene/load/scene_loader.h"
#include "common/scene/scene_builder.h"
#include "common/scene/shapes.h"
#include "common/util/errors.h"

namespace rastray::bench {

namespace {
Scene framed(const MeshData& mesh, const std::string& name, int width, int height) {
  Scene scene;
  scene.name = name;
  scene.materials.push_back(Material{});
  append_mesh(scene, mesh, glm::dmat4(1.0), 0);
  finish_scene(scene);
  frame_bare_mesh(scene, width, height);
  return scene;
}
}  // namespace

Scene sphere_scene(size_t triangles, int width, int height) {
  // uv_sphere(s) has s/2 rings of s sectors: s^2 - 2s triangles (the pole rings are fans).
  int s = std::max(4, int(std::lround(1 + std::sqrt(1.0 + double(triangles)))));
  return framed(shapes::uv_sphere(glm::dvec3(0), 1.0, s), "sphere:" + std::to_string(triangles), width, height);
}

Scene soup_scene(size_t triangles, int width, int height) {
  std::mt19937 rng(20240601u);
  auto unit = [&] { return double(rng()) / 4294967296.0; };  // [0, 1), the same on every standard library
  double edge = 2.0 / std::sqrt(double(std::max<size_t>(triangles, 1)));
  MeshData m;
  for (size_t t = 0; t < triangles; ++t) {
    glm::dvec3 c(unit(), unit(), unit());
    for (int k = 0; k < 3; ++k) m.positions.push_back(c + edge * (glm::dvec3(unit(), unit(), unit()) - 0.5));
    uint32_t i = uint32_t(3 * t);
    m.triangles.push_back({i, i + 1, i + 2});
  }
  return framed(m, "soup:" + std::to_string(triangles), width, height);
}

std::optional<Scene> generated_scene(const std::string& arg, int width, int height) {
  auto colon = arg.find(':');
  if (colon == std::string::npos) return std::nullopt;
  std::string kind = arg.substr(0, colon), count = arg.substr(colon + 1);
  if (kind != "sphere" && kind != "soup") return std::nullopt;
  char* end = nullptr;
  double n = std::strtod(count.c_str(), &end);
  if (count.empty() || *end != '\0' || !(n >= 1 && n <= 2e7))
    throw InputError(arg + ": expected " + kind + ":N with N a triangle count from 1 to 2e7 (e.g. " + kind + ":1e6)");
  size_t triangles = size_t(std::llround(n));
  return kind == "sphere" ? sphere_scene(triangles, width, height) : soup_scene(triangles, width, height);
}

}  // namespace rastray::bench
