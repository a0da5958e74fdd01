// The tori, cylinders and capsules of assets/scenes/: the rasterizer draws a tessellation, the raycaster the
// analytic surface. Every pixel where they disagree on coverage must be a tessellation pixel, the referee
// (whose torus root is polished in long double) must side with the raycaster there, and the disagreement must
// shrink as the tessellation is refined.
#include <gtest/gtest.h>

#include "compare/diff.h"
#include "compare/mismatch.h"
#include "renderers/renderers.h"
#include "renderers/side_description.h"
#include "support/scenes.h"

namespace rastray {
namespace {

// The rasterizer with these options on the left, the raycaster with the defaults on the right.
SideFacts sides(const RenderOptions& raster) {
  return {side_description("raster", raster), side_description("raytrace", RenderOptions{})};
}

class AnalyticShapesAgree : public ::testing::TestWithParam<std::string> {};

TEST_P(AnalyticShapesAgree, CoverageDiffersOnlyByTessellationAndShrinksWithTheLevel) {
  Scene scene = test::asset_scene(GetParam(), 160, 120);
  ASSERT_FALSE(scene.analytic.empty());
  RenderOptions o;
  o.threads = 2;
  const FrameBuffer raytrace = render_with("raytrace", scene, o).frame;
  uint64_t previous = UINT64_MAX;
  for (int level : {8, 32, 128}) {
    o.tessellation = level;
    const FrameBuffer raster = render_with("raster", scene, o).frame;
    DiffReport d = diff(raster, raytrace);
    MismatchReport m = classify_mismatches(scene, raster, raytrace, sides(o), 2);
    for (size_t i = 0; i < raster.prim.size(); ++i) {
      const bool covered_a = raster.prim[i] != kNoPrim, covered_b = raytrace.prim[i] != kNoPrim;
      if (covered_a == covered_b) continue;
      EXPECT_EQ(m.pixel[i], MismatchClass::Tessellation) << GetParam() << " level " << level << " pixel " << i;
      EXPECT_EQ(m.verdict[i], Verdict::RightRight) << GetParam() << " level " << level << " pixel " << i;
    }
    // Strictly fewer at each level, until none: the chords' sagitta falls 16-fold per step.
    if (previous > 0) EXPECT_LT(d.coverage_mismatch, previous) << GetParam() << " level " << level;
    previous = d.coverage_mismatch;
    std::printf("%s level %d: coverage mismatch %llu\n", GetParam().c_str(), level,
                (unsigned long long)d.coverage_mismatch);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, AnalyticShapesAgree, ::testing::Values("torus", "cylinder", "capsule"));

}  // namespace
}  // namespace rastray
