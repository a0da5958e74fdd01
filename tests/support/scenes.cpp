#include <gtest/gtest.h>

#include "support/scenes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "common/scene/load/scene_loader.h"
#include "common/scene/scene_builder.h"
#include "common/scene/shapes.h"
#include "support/test_support.h"

namespace rastray::test {

std::vector<std::string> asset_scene_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(asset("scenes")))
    if (entry.path().extension() == ".json" && entry.path().stem() != "default") names.push_back(entry.path().stem());
  std::sort(names.begin(), names.end());
  names.insert(names.begin(), "default");
  return names;
}

Scene asset_scene(const std::string& name, int width, int height) {
  Scene s = name == "default" ? default_scene() : load_scene(asset("scenes/" + name + ".json"));
  resize_camera(s, width, height);
  return s;
}

Scene lit_square_scene(int width, int height, double distance) {
  Scene s;
  s.name = "lit_square";
  s.materials.push_back(Material{});
  s.materials[0].diffuse = glm::vec3(0.5f, 0.25f, 1.0f);
  append_mesh(s, shapes::quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}), glm::dmat4(1.0), 0);
  s.camera.eye = {0, 0, distance};
  s.camera.target = {0, 0, 0};
  s.camera.fovy_deg = 30;
  s.camera.width = width;
  s.camera.height = height;
  s.camera.near_plane = 0.01;
  s.camera.far_plane = 100;
  s.ambient = glm::vec3(0);
  s.lights = {PointLight{glm::vec3(0, 0, float(distance)), glm::vec3(1), false}};
  finish_scene(s);
  return s;
}

::testing::AssertionResult frames_identical(const FrameBuffer& a, const FrameBuffer& b) {
  if (a.width != b.width || a.height != b.height) return ::testing::AssertionFailure() << "sizes differ";
  size_t color = 0, depth = 0, prim = 0, first = SIZE_MAX;
  for (size_t i = 0; i < a.prim.size(); ++i) {
    bool c = std::memcmp(&a.color[i], &b.color[i], sizeof(glm::vec3)) != 0;
    bool d = std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0;
    bool p = a.prim[i] != b.prim[i];
    color += c;
    depth += d;
    prim += p;
    if ((c || d || p) && first == SIZE_MAX) first = i;
  }
  if (color + depth + prim == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << color << " colour, " << depth << " depth, " << prim
                                       << " prim-id differences; first at pixel (" << first % a.width << ", "
                                       << first / a.width << ")";
}

bool has_nan(const FrameBuffer& f) {
  for (const glm::vec3& c : f.color)
    if (std::isnan(c.x) || std::isnan(c.y) || std::isnan(c.z)) return true;
  for (float d : f.depth)
    if (std::isnan(d)) return true;
  return false;
}

Scene stress_scene(const std::string& name, int width, int height) {
  Scene s = load_scene(asset("scenes/stress/" + name + ".json"));
  if (width > 0) resize_camera(s, width, height);
  return s;
}

CameraFrame pixel_camera(int n) {
  Camera c;
  double d = 100.0;
  c.eye = {n / 2.0, n / 2.0, -d};
  c.target = {n / 2.0, n / 2.0, 0};
  c.up = {0, -1, 0};
  c.fovy_deg = 2 * glm::degrees(std::atan(n / 2.0 / d));  // n pixels subtend n units at distance d
  c.width = c.height = n;
  c.near_plane = 1;
  c.far_plane = 1000;
  return CameraFrame(c);
}

}  // namespace rastray::test
