// What the stepping tests share: the four cursors by name, the scenes they run on, frame comparisons.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "common/scene/load/scene_loader.h"
#include "common/step/loop_cursor.h"
#include "raster/raster_cursors.h"
#include "raytrace/raytrace_cursors.h"
#include "renderers/renderers.h"
#include "support/test_support.h"

namespace rastray::step_test {

inline const std::vector<std::string> kLoops = {"raster", "raster-naive", "raytrace", "raytrace-naive"};

inline std::unique_ptr<LoopCursor> make_cursor(const std::string& loop, const Scene& scene, const RenderOptions& o) {
  if (loop == "raster") return raster::make_fast_cursor(scene, o);
  if (loop == "raster-naive") return raster::make_naive_cursor(scene, o);
  if (loop == "raytrace") return raytrace::make_fast_cursor(scene, o);
  return raytrace::make_naive_cursor(scene, o);
}

inline Scene sized(Scene s, int w, int h) {
  resize_camera(s, w, h);
  return s;
}

// A small scene written inline: two quads crossing each other, one of them through the near plane, a
// triangle hidden exactly behind another (equal depth: the tie rule), a sphere, two lights, one without shadows.
inline Scene inline_scene() {
  const char* json = R"({
    "camera": { "eye": [0, 0.6, 3], "target": [0, 0.2, 0], "fovy": 50, "width": 40, "height": 30, "near": 0.5, "far": 20 },
    "materials": { "red": { "diffuse": [0.9, 0.2, 0.2] }, "blue": { "diffuse": [0.2, 0.3, 0.9], "specular": [0.5, 0.5, 0.5] } },
    "meshes": [
      { "shape": "quad", "corner": [-2, -0.5, -2], "u": [4, 0, 0], "v": [0, 0, 4.8], "material": "red" },
      { "shape": "quad", "corner": [-0.8, -0.5, -0.5], "u": [1.2, 0, 0], "v": [0, 1.4, 0.4], "material": "blue" },
      { "shape": "quad", "corner": [-0.8, -0.5, -0.5], "u": [1.2, 0, 0], "v": [0, 1.4, 0.4], "material": "red" }
    ],
    "spheres": [ { "center": [0.7, 0.0, 0.3], "radius": 0.45, "material": "blue" } ],
    "lights": [ { "position": [2, 3, 2], "color": [1, 1, 1], "shadows": true },
                { "position": [-2, 1, 3], "color": [0.3, 0.3, 0.4], "shadows": false } ]
  })";
  return parse_scene_json(json, test::source_dir(), "inline scene");
}

struct NamedScene {
  std::string name;
  Scene scene;
};
// The default scene at 64x48, the cube asset and the inline scene.
inline std::vector<NamedScene> test_scenes() {
  return {{"default", sized(default_scene(), 64, 48)},
          {"cube", sized(load_scene(test::asset("meshes/cube.obj")), 48, 36)},
          {"inline", inline_scene()}};
}

// The same scene with no light casting shadows: the rasterizers' preview colours are then the final ones.
inline Scene without_shadows(Scene s) {
  for (PointLight& l : s.lights) l.casts_shadows = false;
  return s;
}

template <class T, class A>
bool same_bits(const std::vector<T, A>& a, const std::vector<T, A>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
inline bool same_counters(const Counters& a, const Counters& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline testing::AssertionResult same_frame(const FrameBuffer& a, const FrameBuffer& b) {
  if (a.width != b.width || a.height != b.height) return testing::AssertionFailure() << "sizes differ";
  if (!same_bits(a.prim, b.prim)) return testing::AssertionFailure() << "primitive ids differ";
  if (!same_bits(a.depth, b.depth)) return testing::AssertionFailure() << "depths differ";
  if (!same_bits(a.color, b.color)) return testing::AssertionFailure() << "colours differ";
  if (!same_counters(a.counters, b.counters))
    return testing::AssertionFailure() << "counters differ: tests " << a.counters.intersection_tests << " vs "
                                       << b.counters.intersection_tests << ", shadow " << a.counters.shadow_rays
                                       << " vs " << b.counters.shadow_rays << ", nodes " << a.counters.bvh_nodes_visited
                                       << " vs " << b.counters.bvh_nodes_visited;
  return testing::AssertionSuccess();
}

}  // namespace rastray::step_test
