// Issue 7's acceptance on meshes this project did not make (Debian's assimp-testmodels), at 1024 x 1024:
// raster vs gl coverage and depth, with every disagreement explained by where the pixel centre lies.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "common/scene/load/scene_loader.h"
#include "compare/diff.h"
#include "glref_test_util.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

class GlrefBareMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(GlrefBareMesh, RasterAndGlAgreeAt1024) {
  std::string path = "/usr/share/assimp/models/OBJ/" + GetParam() + ".obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing: apt-get install assimp-testmodels";
  Scene scene = load_scene(path);
  resize_camera(scene, 1024, 1024);
  RenderOptions o;
  o.threads = 2;
  FrameBuffer raster = render_with("raster", scene, o).frame;
  RenderRun gl = render_with("gl", scene, o);
  DiffReport d = diff(raster, gl.frame);
  ASSERT_GT(d.covered_a, 50000u);

  // Depth: the bound, 1e-5 relative on average (measured ~1e-7: near plane 0.6 r, far 4.6 r).
  EXPECT_LE(d.depth_rel.mean, 1e-5);

  // Coverage: the issue asks for <= 1e-5 of covered pixels, under one pixel here. llvmpipe snaps vertices to
  // 1/256 px, so a silhouette pixel whose centre is within ~0.003 px of an edge can flip: a few per mesh,
  // 1e-4 of covered pixels as the bound. A float-setup driver (GALLIUM_DRIVER=softpipe) has no snapping and
  // is held to the bound. Either way every flipped pixel must lie inside the band.
  bool snaps = test::is_llvmpipe(gl.notes);
  double allowed = (snaps ? 1e-4 : 1e-5) * double(d.covered_a);
  EXPECT_LE(double(d.coverage_mismatch), allowed) << (snaps ? "llvmpipe" : "float setup");
  test::ScreenEdges edges(scene, o);
  double worst = 0;
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 1024; ++x) {
      size_t i = raster.index(x, y);
      if ((raster.prim[i] == kNoPrim) == (gl.frame.prim[i] == kNoPrim)) continue;
      worst = std::max(worst, edges.distance_to_edge(x, y, kNoPrim, kNoPrim));
    }
  EXPECT_LE(worst, test::kSnapBand);
  std::printf(
      "%s 1024x1024 (%s): covered %llu, coverage mismatch %llu (%.2g of covered, farthest %.2g px from an edge), "
      "prim mismatch %llu, depth rel mean %.3g max %.3g\n",
      GetParam().c_str(), snaps ? "llvmpipe" : "other driver", (unsigned long long)d.covered_a,
      (unsigned long long)d.coverage_mismatch, double(d.coverage_mismatch) / double(d.covered_a), worst,
      (unsigned long long)d.prim_mismatch, d.depth_rel.mean, d.depth_rel.max);
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, GlrefBareMesh, ::testing::Values("WusonOBJ", "spider"));

}  // namespace
}  // namespace rastray
