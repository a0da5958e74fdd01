// One exact decision for "which triangle owns this pixel": on every stress scene, raster and raytrace may show
// different triangles only where the referee (compare/referee.h) says the exact answer is a tie -- and since
// both break ties by the same rule, not even there. Spheres are left out (the rasterizer tessellates them).
// Before the loops decided near-ties exactly, needle_fan had 2 076 primitive and 1 647 coverage mismatches,
// coplanar_fan 201, coplanar 412 (docs/stiff_cases.md, case 24).
#include <gtest/gtest.h>

#include "compare/mismatch.h"
#include "renderers/renderers.h"
#include "renderers/side_description.h"
#include "support/scenes.h"

namespace rastray {
namespace {

class ExactOwnership : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactOwnership, RasterAndRaytraceDifferOnlyOnSpheres) {
  Scene s = test::stress_scene(GetParam());
  RenderOptions o;
  o.threads = 2;
  FrameBuffer raster = render_with("raster", s, o).frame, raytrace = render_with("raytrace", s, o).frame;
  const SideFacts sides{side_description("raster", o), side_description("raytrace", o)};
  MismatchReport r = classify_mismatches(s, raster, raytrace, sides, 2);
  const uint32_t triangles = uint32_t(s.triangles.size());
  uint64_t differ = 0, not_tie = 0;
  for (size_t i = 0; i < raster.prim.size(); ++i) {
    uint32_t a = raster.prim[i], b = raytrace.prim[i];
    if (a == b || (a != kNoPrim && a >= triangles) || (b != kNoPrim && b >= triangles)) continue;
    ++differ;
    not_tie += r.verdict[i] != Verdict::Tie;
  }
  EXPECT_EQ(not_tie, 0u) << differ << " triangle pixels differ";
  EXPECT_EQ(differ, 0u) << "ties are broken by one rule in both loops";
}

INSTANTIATE_TEST_SUITE_P(StressScenes, ExactOwnership,
                         ::testing::Values("needle_fan", "coplanar_fan", "coplanar_fan_1e-6", "coplanar_fan_1e6",
                                           "coplanar", "pixel_centre_grid", "depth_range", "grazing", "slivers",
                                           "near_plane", "offset_1e5", "offset_1e7", "shadow_acne"));

}  // namespace
}  // namespace rastray
