// Issue 7's bound, met by drawing the same triangles in the same arithmetic: llvmpipe snaps screen vertices to
// 1/256 px and evaluates its edge functions exactly in integers, which is the software rasterizer's
// `--edge-functions fixed8`. With it, raster vs gl must differ in coverage on at most 1e-5 of the covered
// pixels at 1024 x 1024 on every asset scene and on meshes this project did not make (the default double
// edge functions give 2.3e-5 on WusonOBJ and 5.5e-5 on spider: bare_mesh_test.cpp).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "common/scene/load/scene_loader.h"
#include "compare/diff.h"
#include "glref_test_util.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

constexpr int kSize = 1024;

// The asset scenes and Debian's assimp-testmodels meshes (skipped when not installed).
std::vector<std::string> cases() {
  std::vector<std::string> names = test::asset_scene_names();
  names.push_back("obj:WusonOBJ");
  names.push_back("obj:spider");
  return names;
}

class GlrefLlvmpipeArithmetic : public ::testing::TestWithParam<std::string> {};

TEST_P(GlrefLlvmpipeArithmetic, Fixed8RasterMeetsTheCoverageBound) {
  const std::string& name = GetParam();
  Scene scene;
  if (name.rfind("obj:", 0) == 0) {
    std::string path = "/usr/share/assimp/models/OBJ/" + name.substr(4) + ".obj";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing: apt-get install assimp-testmodels";
    scene = load_scene(path);
    resize_camera(scene, kSize, kSize);
  } else {
    scene = test::asset_scene(name, kSize, kSize);
  }
  RenderOptions o;
  o.threads = 2;
  RenderRun gl = render_with("gl", scene, o);
  if (!test::is_llvmpipe(gl.notes)) GTEST_SKIP() << "the GL is not llvmpipe: its snapping is not 8 sub-pixel bits";
  o.edge_functions = EdgeFunctions::Fixed8;
  FrameBuffer raster = render_with("raster", scene, o).frame;
  DiffReport d = diff(raster, gl.frame);
  ASSERT_GT(d.covered_a, 10000u);
  // The bounds. What is left is float against double in the vertex transform: a vertex whose
  // position lies within rounding of a 1/256 step boundary snaps to the neighbouring step (measured: 0 pixels
  // on the bare meshes, 1 of 597 874 on the textured cube).
  EXPECT_LE(double(d.coverage_mismatch), 1e-5 * double(d.covered_a)) << name;
  // Depth: snapped vertices move the interpolated depth by up to 1/512 px of slope; GL's float depth adds
  // its quantization (measured mean 0.7e-6 .. 5.3e-6).
  EXPECT_LE(d.depth_rel.mean, 1e-5) << name;
  std::printf(
      "%s %dx%d raster fixed8 vs llvmpipe: covered %llu, coverage mismatch %llu (%.2g), prim mismatch %llu, "
      "depth rel mean %.3g\n",
      name.c_str(), kSize, kSize, (unsigned long long)d.covered_a, (unsigned long long)d.coverage_mismatch,
      double(d.coverage_mismatch) / double(d.covered_a), (unsigned long long)d.prim_mismatch, d.depth_rel.mean);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlrefLlvmpipeArithmetic, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

}  // namespace
}  // namespace rastray
