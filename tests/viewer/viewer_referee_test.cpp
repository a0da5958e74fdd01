// The diff panel's "who is right" mode in a real X server: `rastray view --diff-mode referee --screenshot`,
// its sidecar's referee numbers against compare's classify_mismatches on the CLI's frames of the same scene,
// and its picture against compare's mismatch_overlay of that report. Both exact: the frames are the same
// bits, and the panel's pixels are uploaded as bytes and shown 1:1 with nearest filtering (no GPU rounding).
#include <gtest/gtest.h>

#include "common/scene/load/scene_loader.h"
#include "compare/mismatch.h"
#include "renderers/renderers.h"
#include "renderers/side_description.h"
#include "support/test_support.h"
#include "viewer/viewer_test_util.h"

namespace rastray {
namespace {

// The path in double quotes, for the shell. (Appended, not `"\"" + s + "\""`: GCC 12 warns falsely on that.)
std::string q(const std::filesystem::path& p) {
  std::string s = "\"";
  s += p.string();
  s += '"';
  return s;
}

TEST(ViewerReferee, WhoIsRightShowsTheRefereesClassesAndVerdicts) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  const std::filesystem::path dir = test::temp_dir(), scene_path = test::asset("scenes/default.json");
  std::string log;
  int status = test::run_viewer(q(scene_path) +
                                    " --size 320x240 --left raster --right raytrace --diff-mode referee "
                                    "--screenshot " +
                                    q(dir / "referee.png"),
                                log);
  ASSERT_EQ(status, 0) << log;
  test::Screenshot shot = test::read_screenshot(dir / "referee.png");
  const nlohmann::json& panel = shot.sidecar["panels"][2];
  ASSERT_TRUE(panel.contains("referee")) << panel.dump();
  EXPECT_EQ(panel["scale"].get<double>(), 1.0) << "not drawn 1:1";

  // The same judgement on the CLI's frames: every class count and every verdict count equal.
  Scene scene = load_scene(scene_path);
  resize_camera(scene, 320, 240);
  RenderOptions options;
  FrameBuffer a = render_with("raster", scene, options).frame, b = render_with("raytrace", scene, options).frame;
  const SideFacts sides{side_description("raster", options), side_description("raytrace", options)};
  MismatchReport report = classify_mismatches(scene, a, b, sides);
  EXPECT_EQ(panel["referee"]["classes"], to_json(report));
  EXPECT_EQ(panel["referee"]["verdicts"], referee_json(report));
  // What the default scene shows (docs/conventions.md): the raycaster right wherever they dispute, the
  // sphere's silhouette and the shadow map's outlines.
  EXPECT_GT(report.verdicts[size_t(Verdict::RightRight)], 0u);
  EXPECT_EQ(report.verdicts[size_t(Verdict::LeftRight)], 0u);
  EXPECT_GT(report.count[size_t(MismatchClass::Tessellation)], 1000u);

  // The picture: compare's overlay of that report (its frame part, left of the legend), pixel for pixel.
  Image8 shown = shot.panel("diff");
  ASSERT_EQ(shown.width, 320);
  ASSERT_EQ(shown.height, 240);
  Image8 overlay = mismatch_overlay(report, a), expected(320, 240);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) expected.set(x, y, overlay.get(x, y));
  test::ImageAgreement agree = test::compare_images(shown, expected);
  EXPECT_EQ(agree.max_difference, 0);
  // A pixel on the sphere: tessellation sky blue.
  glm::u8vec3 probed = shown.get(230, 100), magenta = mismatch_color(MismatchClass::Tessellation);
  EXPECT_EQ(probed, magenta) << int(probed.r) << " " << int(probed.g) << " " << int(probed.b);
  EXPECT_EQ(report.pixel[a.index(230, 100)], MismatchClass::Tessellation);
}

TEST(ViewerCli, AnUnknownDiffModeIsBadInput) {
  auto r = test::run_cli("view --diff-mode who --screenshot /tmp/never.png");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--diff-mode: expected depth, colour, mismatch, referee or shadows, got who"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace rastray
