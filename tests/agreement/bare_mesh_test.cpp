// The spine's acceptance on a mesh this project did not make (Debian's assimp-testmodels).
#include <gtest/gtest.h>

#include <filesystem>

#include "common/scene/load/scene_loader.h"
#include "compare/diff.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

const char* kWuson = "/usr/share/assimp/models/OBJ/WusonOBJ.obj";

TEST(AgreementBareMesh, WusonAt1024) {
  if (!std::filesystem::exists(kWuson)) GTEST_SKIP() << kWuson << " missing: apt-get install assimp-testmodels";
  Scene scene = load_scene(kWuson);
  resize_camera(scene, 1024, 1024);
  RenderOptions o;
  o.threads = 2;
  FrameBuffer raster = render_with("raster", scene, o).frame;
  FrameBuffer raytrace = render_with("raytrace", scene, o).frame;
  EXPECT_FALSE(test::has_nan(raster));
  EXPECT_FALSE(test::has_nan(raytrace));
  DiffReport d = diff(raster, raytrace);
  ASSERT_GT(d.covered_a, 50000u);
  // Issue 2's bounds: coverage mismatch <= 1e-5 of covered pixels, mean relative depth difference <= 1e-6.
  EXPECT_LE(double(d.coverage_mismatch), 1e-5 * double(d.covered_a));
  EXPECT_LE(d.depth_rel.mean, 1e-6);
  std::printf(
      "Wuson 1024x1024: covered %llu, coverage mismatch %llu, prim mismatch %llu, depth rel mean %.3g max %.3g\n",
      (unsigned long long)d.covered_a, (unsigned long long)d.coverage_mismatch, (unsigned long long)d.prim_mismatch,
      d.depth_rel.mean, d.depth_rel.max);
}

}  // namespace
}  // namespace rastray
