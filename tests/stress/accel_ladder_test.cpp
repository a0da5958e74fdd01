// Every rung of the raycaster's acceleration ladder (--accel) is the naive raycaster made faster, so each must
// draw raytrace-naive's frame bit for bit -- colour, depth and ids, shadow rays included -- on every stress and
// asset scene: a rung that skips a primitive the ray hits (a grid cell missed at a corner, a kd cell lost to
// rounding at its plane, a bounding sphere a little too tight) shows here as a pixel with another id.
// Variants: the default test, and the float tests whose hits can lie off the triangle's box (the grid and the
// kd-tree then walk a thick ray).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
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
                             {"moller_float", RayTriangleMethod::MollerTrumbore, Precision::Float}};

std::vector<std::string> stress_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RASTRAY_SOURCE_DIR) + "/assets/scenes/stress"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

using Param = std::tuple<std::string, int>;
class AccelLadder : public ::testing::TestWithParam<Param> {};

TEST_P(AccelLadder, EveryRungIsRaytraceNaiveBitForBit) {
  const auto& [scene_name, v] = GetParam();
  const bool huge = scene_name == "million_subpixel";
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer the seven structures' builds over a million triangles take more than the test's ten
  // minutes; the Release suite runs it (about 10 s).
  if (huge) GTEST_SKIP() << "the million-triangle scene runs in the Release suite only";
#endif
  Scene scene = scene_name.rfind("asset:", 0) == 0 ? test::asset_scene(scene_name.substr(6), 48, 36)
                                                   : test::stress_scene(scene_name, huge ? 4 : 48, huge ? 3 : 36);
  RenderOptions o;
  o.threads = 2;
  o.ray_triangle = kVariants[v].method;
  o.precision = kVariants[v].precision;
  FrameBuffer naive = render_with("raytrace-naive", scene, o).frame;
  for (const auto& [accel, name] : kAccelNames) {
    o.accel = accel;
    FrameBuffer fast = render_with("raytrace", scene, o).frame;
    EXPECT_TRUE(test::frames_identical(naive, fast)) << scene_name << " " << kVariants[v].name << " --accel " << name;
  }
}

std::vector<Param> all_params() {
  std::vector<std::string> scenes = stress_names();
  for (const std::string& a : test::asset_scene_names()) scenes.push_back("asset:" + a);
  std::vector<Param> out;
  // The million sub-pixel triangles in the default test only: 15 s a variant.
  for (const std::string& s : scenes)
    for (int v = 0; v < (s == "million_subpixel" ? 1 : int(std::size(kVariants))); ++v) out.emplace_back(s, v);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryScene, AccelLadder, ::testing::ValuesIn(all_params()), [](const auto& info) {
  std::string s = std::get<0>(info.param);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s + "_" + kVariants[std::get<1>(info.param)].name;
});

}  // namespace
}  // namespace rastray
