// The viewer in a real X server: `rastray view ... --screenshot` under xvfb-run, then the screenshot
// checked panel by panel against the CLI's renders of the same scene, and a stepped cursor's partial frame.
//
// Tolerance: the panels show the frames' linear colour through shaders/display.frag, which encodes sRGB in
// the GPU's float arithmetic where the CLI's PNG is encoded on the CPU; a channel may differ by one level
// where the two roundings fall on either side of a half. So: every channel within 1 level, and at least
// 99% of the pixels identical. The diff panel is heatmap.frag, the CPU heatmap's map in float: its special
// colours must agree exactly, its interpolated ramp within 3 levels.
#include <gtest/gtest.h>

#include "common/image/heatmap.h"
#include "common/scene/load/scene_loader.h"
#include "raytrace/raytrace_cursors.h"
#include "renderers/renderers.h"
#include "support/test_support.h"
#include "viewer/drawn_pixels.h"
#include "viewer/viewer_test_util.h"

namespace rastray {
namespace {

constexpr int kMaxLevels = 1;
constexpr double kMinIdentical = 0.99;

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

class ViewerScreenshot : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::have_xvfb_run())
      GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb): no X server to run the viewer in";
    dir = test::temp_dir();
    scene_path = test::asset("scenes/default.json");
  }
  Image8 cli_render(const std::string& renderer) {
    auto out = dir / (renderer + ".png");
    auto r = test::run_cli("render " + q(scene_path) + " --renderer " + renderer + " --size 320x240 --out " + q(out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return drop_alpha(read_png(out));
  }
  std::filesystem::path dir, scene_path;
};

TEST_F(ViewerScreenshot, PanelsMatchTheCliRenders) {
  std::string log;
  int status = test::run_viewer(
      q(scene_path) + " --size 320x240 --left raster --right raytrace --frames 3 --screenshot " + q(dir / "shot.png"),
      log);
  ASSERT_EQ(status, 0) << log;
  test::Screenshot shot = test::read_screenshot(dir / "shot.png");
  for (const auto& p : shot.sidecar["panels"])
    EXPECT_EQ(p["scale"].get<double>(), 1.0) << p.dump() << ": not drawn 1:1";

  Image8 left = shot.panel("left"), right = shot.panel("right"), heat = shot.panel("diff");
  ASSERT_EQ(left.width, 320);
  ASSERT_EQ(left.height, 240);
  // Present and not blank: a rendered scene has thousands of colours; a heatmap at least grey, red and black.
  EXPECT_GT(test::distinct_colours(left), 1000u);
  EXPECT_GT(test::distinct_colours(right), 1000u);
  EXPECT_GE(test::distinct_colours(heat), 3u);

  test::ImageAgreement l = test::compare_images(left, cli_render("raster"));
  EXPECT_LE(l.max_difference, kMaxLevels);
  EXPECT_GE(l.identical_fraction, kMinIdentical);
  test::ImageAgreement r = test::compare_images(right, cli_render("raytrace"));
  EXPECT_LE(r.max_difference, kMaxLevels);
  EXPECT_GE(r.identical_fraction, kMinIdentical);

  // The diff panel against the CPU heatmap of the same two frames at the same scale.
  Scene scene = load_scene(scene_path);
  resize_camera(scene, 320, 240);
  RenderOptions options;
  FrameBuffer a = render_with("raster", scene, options).frame, b = render_with("raytrace", scene, options).frame;
  double scale = shot.sidecar["panels"][2]["depth_scale"];
  EXPECT_NEAR(scale, auto_heatmap_scale(a, b), 1e-6 * scale);
  Image8 expected = depth_heatmap(a, b, scale);
  int special_wrong = 0, ramp_worst = 0;
  const glm::u8vec3 specials[] = {kHeatEqual, kHeatOnlyA, kHeatOnlyB, kHeatPrimMismatch, kHeatMissBoth};
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      glm::u8vec3 want = expected.get(x, y), got = heat.get(x, y);
      bool special = std::find(std::begin(specials), std::end(specials), want) != std::end(specials);
      if (special)
        special_wrong += want != got;
      else
        ramp_worst = std::max(
            {ramp_worst, std::abs(int(want.r) - got.r), std::abs(int(want.g) - got.g), std::abs(int(want.b) - got.b)});
    }
  EXPECT_EQ(special_wrong, 0);
  EXPECT_LE(ramp_worst, 3);
  std::cout << "left: max " << l.max_difference << " levels, " << 100 * l.identical_fraction
            << "% identical; right: max " << r.max_difference << ", " << 100 * r.identical_fraction
            << "% identical; heatmap ramp max " << ramp_worst << "\n";
}

TEST_F(ViewerScreenshot, StepOuterShowsTheCursorsPartialFrame) {
  // The raycaster's outer loop is pixels in scan order: K outer steps fill the first K pixels.
  const int width = 160, height = 120;
  const uint64_t steps = uint64_t(width) * 50 + 37;
  std::string log;
  int status = test::run_viewer(q(scene_path) + " --size 160x120 --left raytrace --right raytrace-naive --step-outer " +
                                    std::to_string(steps) + " --screenshot " + q(dir / "step.png"),
                                log);
  ASSERT_EQ(status, 0) << log;
  test::Screenshot shot = test::read_screenshot(dir / "step.png");
  ASSERT_TRUE(shot.sidecar.contains("stepping")) << shot.sidecar.dump();
  EXPECT_EQ(shot.sidecar["stepping"]["cursors"][0]["outer"].get<uint64_t>(), steps);
  EXPECT_EQ(shot.sidecar["stepping"]["cursors"][1]["outer"].get<uint64_t>(), steps);

  Scene scene = load_scene(scene_path);
  resize_camera(scene, width, height);
  RenderOptions options;
  auto fast = raytrace::make_fast_cursor(scene, options);
  fast->advance(StepUnit::Outer, steps);
  auto naive = raytrace::make_naive_cursor(scene, options);
  naive->advance(StepUnit::Outer, steps);
  // The pixels the loops have not reached yet are drawn as "not yet drawn" (a checker of two slate tones).
  Image8 want_left = encode_srgb(fast->frame()), want_right = encode_srgb(naive->frame());
  viewer::paint_not_drawn(want_left, viewer::drawn_pixels(*fast));
  viewer::paint_not_drawn(want_right, viewer::drawn_pixels(*naive));
  Image8 left = shot.panel("left"), right = shot.panel("right");
  // The current pixel and primitive are drawn over the frame: leave those pixels out.
  std::vector<bool> mask_left = test::overlay_mask(shot.sidecar["panels"][0]);
  std::vector<bool> mask_right = test::overlay_mask(shot.sidecar["panels"][1]);
  test::ImageAgreement l = test::compare_images(left, want_left, &mask_left);
  test::ImageAgreement r = test::compare_images(right, want_right, &mask_right);
  EXPECT_GT(l.compared, size_t(width) * height / 2);
  EXPECT_GT(r.compared, size_t(width) * height / 2);
  EXPECT_LE(l.max_difference, kMaxLevels);
  EXPECT_GE(l.identical_fraction, kMinIdentical);
  EXPECT_LE(r.max_difference, kMaxLevels);
  EXPECT_GE(r.identical_fraction, kMinIdentical);
  // And it is partial: every pixel below the cursor is "not yet drawn", and the diff panel shows them so too
  // (both loops are at the same pixel) instead of calling them a disagreement; the rows above are drawn.
  Image8 background(
      width, height,
      glm::u8vec3(srgb_encode(scene.background.r), srgb_encode(scene.background.g), srgb_encode(scene.background.b)));
  const Image8 diff = shot.frame("diff");
  std::vector<bool> mask_diff = test::overlay_mask(shot.sidecar["panels"][2]);
  auto not_drawn = [](glm::u8vec3 c) { return c == viewer::kNotDrawnColour || c == viewer::kNotDrawnColour2; };
  size_t below = 0, unreached_below = 0, diff_unreached = 0, painted_above = 0, expected_above = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (mask_left[size_t(y) * width + x] || mask_diff[size_t(y) * width + x]) continue;
      if (y > 51) {
        ++below;
        unreached_below += not_drawn(left.get(x, y));
        diff_unreached += not_drawn(diff.get(x, y));
      }
      if (y < 50) {
        painted_above += left.get(x, y) != background.get(x, y);
        expected_above += want_left.get(x, y) != background.get(x, y);
      }
    }
  EXPECT_GT(below, 0u);
  EXPECT_EQ(unreached_below, below);
  EXPECT_EQ(diff_unreached, below);
  EXPECT_GT(expected_above, 500u);  // the top rows do show geometry (the torus, the floor's far edge)
  EXPECT_EQ(painted_above, expected_above);
  // The diff's counts are of the pixels both loops have drawn: the first `steps` of the scan.
  const nlohmann::json& numbers = shot.sidecar["numbers"]["values"];
  EXPECT_EQ(numbers["diff.drawn"].get<uint64_t>(), steps);
  EXPECT_EQ(numbers["diff.coverage_mismatch"].get<uint64_t>(), 0u);
}

TEST(ViewerCli, AMissingSceneIsBadInputBeforeAnyWindow) {
  auto r = test::run_cli("view /nonexistent/scene.json --screenshot /tmp/never.png");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/scene.json"), std::string::npos) << r.err;
}

TEST(ViewerCli, AnUnknownRendererIsBadInput) {
  auto r = test::run_cli("view --left rasterz --screenshot /tmp/never.png");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("rasterz"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

TEST_F(ViewerScreenshot, NaiveLoopsFillInProgressivelyAndEndAtTheCliFrame) {
  // Small, so the naive loops (every pixel against every primitive) take a second or two.
  std::string log;
  int status = test::run_viewer(
      q(scene_path) + " --size 96x72 --left raster-naive --right raytrace-naive --screenshot " + q(dir / "naive.png"),
      log);
  ASSERT_EQ(status, 0) << log;
  test::Screenshot shot = test::read_screenshot(dir / "naive.png");
  for (int side = 0; side < 2; ++side) {
    const auto& p = shot.sidecar["panels"][side];
    EXPECT_TRUE(p["progressive"].get<bool>()) << p.dump();
    EXPECT_GE(p["partial_frames"].get<int>(), 2) << "the panel showed no frames on the way: " << p.dump();
  }
  auto render = [&](const std::string& renderer) {
    auto out = dir / (renderer + ".png");
    auto r = test::run_cli("render " + q(scene_path) + " --renderer " + renderer + " --size 96x72 --out " + q(out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return drop_alpha(read_png(out));
  };
  test::ImageAgreement l = test::compare_images(shot.panel("left"), render("raster-naive"));
  test::ImageAgreement r = test::compare_images(shot.panel("right"), render("raytrace-naive"));
  EXPECT_LE(l.max_difference, kMaxLevels);
  EXPECT_GE(l.identical_fraction, kMinIdentical);
  EXPECT_LE(r.max_difference, kMaxLevels);
  EXPECT_GE(r.identical_fraction, kMinIdentical);
}

}  // namespace
}  // namespace rastray
