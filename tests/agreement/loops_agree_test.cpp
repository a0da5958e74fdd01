// The two loop orders on every asset scene: the lecture's claim that they draw the same picture.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/diff.h"
#include "renderers/renderers.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

RenderOptions two_threads() {
  RenderOptions o;
  o.threads = 2;
  return o;
}

class AgreementPerScene : public ::testing::TestWithParam<std::string> {};

// Naive loops: the same ray test in the other loop order, shadows included: bit-identical.
TEST_P(AgreementPerScene, NaiveLoopsAreBitIdentical) {
  Scene scene = test::asset_scene(GetParam(), 64, 48);
  FrameBuffer raster = render_with("raster-naive", scene, two_threads()).frame;
  FrameBuffer raytrace = render_with("raytrace-naive", scene, two_threads()).frame;
  EXPECT_TRUE(test::frames_identical(raster, raytrace));
  EXPECT_GT(raster.covered_count(), 0u);
}

// The BVH finds the same closest hit (ties to the lower id) and the same occlusion as testing every primitive.
TEST_P(AgreementPerScene, BvhRaycasterEqualsNaiveRaycaster) {
  Scene scene = test::asset_scene(GetParam(), 96, 72);
  EXPECT_TRUE(test::frames_identical(render_with("raytrace-naive", scene, two_threads()).frame,
                                     render_with("raytrace", scene, two_threads()).frame));
}

// Fast rasterizer against the naive one (same loop order, different coverage arithmetic): visibility agrees
// except at sphere silhouettes, where the rasterizer draws a tessellation (chords within 0.02 px).
TEST_P(AgreementPerScene, FastRasterizerMatchesNaiveVisibility) {
  Scene scene = test::asset_scene(GetParam(), 96, 72);
  FrameBuffer naive = render_with("raster-naive", scene, two_threads()).frame;
  FrameBuffer fast = render_with("raster", scene, two_threads()).frame;
  DiffReport d = diff(naive, fast);
  // A tessellated silhouette is off by at most 0.02 px, so only a pixel whose centre is that close to the
  // circle can flip: a handful per sphere (or torus, cylinder, capsule). Without them the edge arithmetic
  // differs only below 1e-12 px.
  uint64_t allowed = 4 * (scene.spheres.size() + scene.analytic.size());
  EXPECT_LE(d.coverage_mismatch, allowed);
  EXPECT_FALSE(test::has_nan(fast));
}

// Raster against raytrace, the tool's headline: every asset scene, no NaN, coverage equal but at spheres,
// depths equal to float rounding where the same triangle is seen.
TEST_P(AgreementPerScene, RasterAgreesWithRaytrace) {
  Scene scene = test::asset_scene(GetParam(), 256, 192);
  FrameBuffer raster = render_with("raster", scene, two_threads()).frame;
  FrameBuffer raytrace = render_with("raytrace", scene, two_threads()).frame;
  EXPECT_FALSE(test::has_nan(raster));
  EXPECT_FALSE(test::has_nan(raytrace));
  DiffReport d = diff(raster, raytrace);
  const size_t tessellated = scene.spheres.size() + scene.analytic.size();
  uint64_t allowed = 8 * tessellated;
  EXPECT_LE(d.coverage_mismatch, allowed) << GetParam();
  if (tessellated == 0) {
    // Both compute depth in double from the same float vertices; the float depth buffer rounds each
    // once (half an ulp, 6e-8 relative), so a relative mean above 1e-7 would be a real disagreement.
    EXPECT_LE(d.depth_rel.mean, 1e-7) << GetParam();
  } else {
    // A tessellated sphere (or shape) lies inside the true one by the chord sagitta (~1e-4 relative on it),
    // and the few silhouette pixels where it and the true sphere see different surfaces differ by up to ~0.5
    // relative each: about 1 pixel in 10^4 of those, so the mean stays below 1e-4.
    EXPECT_LE(d.depth_rel.mean, 1e-4) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Assets, AgreementPerScene, ::testing::ValuesIn(test::asset_scene_names()),
                         [](const auto& info) { return info.param; });

// A camera-facing square under a light at the eye: colour = albedo * (n . l), known in closed form.
class AgreementAnalytic : public ::testing::TestWithParam<std::string> {};

TEST_P(AgreementAnalytic, LitSquareMatchesClosedForm) {
  const int w = 40, h = 30;
  const double distance = 5;
  Scene scene = test::lit_square_scene(w, h, distance);
  FrameBuffer f = render_with(GetParam(), scene, two_threads()).frame;
  CameraFrame cam(scene.camera);
  size_t covered = 0;
  double max_error = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      glm::dvec3 d = cam.pixel_direction(x, y);
      glm::dvec3 p = cam.eye + d * (distance / -d.z);  // where the pixel ray meets the plane z = 0
      bool inside = std::abs(p.x) < 1 && std::abs(p.y) < 1;
      size_t i = f.index(x, y);
      ASSERT_EQ(f.covered(i), inside) << "pixel " << x << "," << y;
      if (!inside) continue;
      ++covered;
      double n_dot_l = distance / glm::length(cam.eye - p);  // light at the eye, normal +z
      glm::dvec3 expected = glm::dvec3(0.5, 0.25, 1.0) * n_dot_l;
      max_error = std::max(max_error, glm::length(glm::dvec3(f.color[i]) - expected));
      // Depth is the eye-space distance along the view axis: the plane is at exactly `distance`.
      EXPECT_NEAR(f.depth[i], distance, 5e-6);  // float depth: half an ulp of 5 is 2.4e-7
    }
  }
  EXPECT_GT(covered, 100u);
  // Shading runs in float from float positions: a few ulps of 1.
  EXPECT_LT(max_error, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Loops, AgreementAnalytic,
                         ::testing::Values("raster", "raster-naive", "raytrace", "raytrace-naive"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace rastray
