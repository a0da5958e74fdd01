// The BVH raycaster is the naive raycaster made fast, so it must draw the same frame bit for bit in every
// ray-triangle variant, not only in the default one: a box test that is not conservative for the rounded ray a
// float test sees loses hits the naive loop finds (cracks along rows and columns of the pixel-centre grid).
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

struct Variant {
  const char* name;
  RayTriangleMethod method;
  Precision precision;
};
const Variant kVariants[] = {{"watertight_double", RayTriangleMethod::Watertight, Precision::Double},
                             {"watertight_float", RayTriangleMethod::Watertight, Precision::Float},
                             {"moller_double", RayTriangleMethod::MollerTrumbore, Precision::Double},
                             {"moller_float", RayTriangleMethod::MollerTrumbore, Precision::Float},
                             {"planar_double", RayTriangleMethod::Planar, Precision::Double},
                             {"planar_float", RayTriangleMethod::Planar, Precision::Float}};

// Every stress scene (the million sub-pixel triangles at 8x6: the naive loop tests them all per pixel).
const char* kStressScenes[] = {"slivers",     "pixel_centre_grid", "grazing",      "offset_1e5",        "offset_1e7",
                               "depth_range", "coplanar",          "near_plane",   "shadow_acne",       "million_subpixel",
                               "needle_fan",  "coplanar_fan",      "coplanar_fan_1e-6", "coplanar_fan_1e6",
                               "shadow_offset_0", "shadow_offset_1e6", "shadow_offset_1e7", "shadow_scale_1e-6"};

using Param = std::tuple<std::string, int>;
class FastEqualsNaive : public ::testing::TestWithParam<Param> {};

TEST_P(FastEqualsNaive, RaytraceIsRaytraceNaiveBitForBit) {
  const auto& [scene_name, v] = GetParam();
  const bool huge = scene_name == "million_subpixel";
  Scene scene = scene_name.rfind("asset:", 0) == 0 ? test::asset_scene(scene_name.substr(6), 64, 48)
                                                   : test::stress_scene(scene_name, huge ? 8 : 64, huge ? 6 : 48);
  RenderOptions o;
  o.threads = 2;
  o.ray_triangle = kVariants[v].method;
  o.precision = kVariants[v].precision;
  FrameBuffer naive = render_with("raytrace-naive", scene, o).frame;
  FrameBuffer fast = render_with("raytrace", scene, o).frame;
  EXPECT_TRUE(test::frames_identical(naive, fast)) << scene_name << " " << kVariants[v].name;
}

std::vector<Param> all_params() {
  std::vector<std::string> scenes(std::begin(kStressScenes), std::end(kStressScenes));
  for (const std::string& a : test::asset_scene_names()) scenes.push_back("asset:" + a);
  std::vector<Param> out;
  for (const std::string& s : scenes)
    for (int v = 0; v < int(std::size(kVariants)); ++v) out.emplace_back(s, v);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryVariant, FastEqualsNaive, ::testing::ValuesIn(all_params()), [](const auto& info) {
  std::string s = std::get<0>(info.param);
  for (char& c : s)
    if (c == ':' || c == '-') c = '_';
  return s + "_" + kVariants[std::get<1>(info.param)].name;
});

}  // namespace
}  // namespace rastray
