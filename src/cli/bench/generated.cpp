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

Scene stadium_scene(size_t triangles, int width, int height) {
  int s = std::max(4, int(std::lround(1 + std::sqrt(1.0 + double(triangles)))));
  Scene scene = framed(shapes::uv_sphere(glm::dvec3(0), 1.0, s), "stadium:" + std::to_string(triangles), width,
                       height);
  // The stadium, added after framing so the camera stays on the sphere: a floor and 64 walls at radius 200.
  MeshData stadium;
  auto quad = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d) {
    uint32_t i = uint32_t(stadium.positions.size());
    stadium.positions.insert(stadium.positions.end(), {a, b, c, d});
    stadium.triangles.push_back({i, i + 1, i + 2});
    stadium.triangles.push_back({i, i + 2, i + 3});
  };
  quad({-200, -1.5, -200}, {-200, -1.5, 200}, {200, -1.5, 200}, {200, -1.5, -200});
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 64; ++k) {
    double a0 = 2 * pi * k / 64, a1 = 2 * pi * (k + 1) / 64;
    glm::dvec3 p0(200 * std::cos(a0), -1.5, 200 * std::sin(a0)), p1(200 * std::cos(a1), -1.5, 200 * std::sin(a1));
    quad(p0, p1, p1 + glm::dvec3(0, 50, 0), p0 + glm::dvec3(0, 50, 0));
  }
  const uint32_t ball = uint32_t(scene.triangles.size());
  append_mesh(scene, stadium, glm::dmat4(1.0), 0);
  finish_scene(scene);
  scene.meshes = {{0, ball}, {ball, uint32_t(scene.triangles.size()) - ball}};  // two objects for sphere/box
  scene.camera.far_plane = 1000;
  return scene;
}

Scene unequal_scene(size_t triangles, int width, int height) {
  std::mt19937 rng(20261217u);
  auto unit = [&] { return double(rng()) / 4294967296.0; };
  MeshData m;
  auto triangle = [&](glm::dvec3 c, double edge) {
    uint32_t i = uint32_t(m.positions.size());
    for (int k = 0; k < 3; ++k) m.positions.push_back(c + edge * (glm::dvec3(unit(), unit(), unit()) - 0.5));
    m.triangles.push_back({i, i + 1, i + 2});
  };
  for (size_t t = 0; t < triangles; ++t) triangle(glm::dvec3(unit(), unit(), unit()), 1e-2);
  for (size_t t = 0; t < std::max<size_t>(1, triangles / 100); ++t) triangle(glm::dvec3(unit(), unit(), unit()), 0.5);
  return framed(m, "unequal:" + std::to_string(triangles), width, height);
}

std::optional<Scene> generated_scene(const std::string& arg, int width, int height) {
  auto colon = arg.find(':');
  if (colon == std::string::npos) return std::nullopt;
  std::string kind = arg.substr(0, colon), count = arg.substr(colon + 1);
  if (kind != "sphere" && kind != "soup" && kind != "stadium" && kind != "unequal") return std::nullopt;
  char* end = nullptr;
  double n = std::strtod(count.c_str(), &end);
  if (count.empty() || *end != '\0' || !(n >= 1 && n <= 2e7))
    throw InputError(arg + ": expected " + kind + ":N with N a triangle count from 1 to 2e7 (e.g. " + kind + ":1e6)");
  size_t triangles = size_t(std::llround(n));
  if (kind == "stadium") return stadium_scene(triangles, width, height);
  if (kind == "unequal") return unequal_scene(triangles, width, height);
  return kind == "sphere" ? sphere_scene(triangles, width, height) : soup_scene(triangles, width, height);
}

}  // namespace rastray::bench
