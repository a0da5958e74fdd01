// The lessons and the projector layout in a real X server. One viewer run shoots every lesson
// (`--lesson all`); each sidecar must show the lesson's own state (its tab, lab page, renderers, diff mode,
// stepping), and the shadow lesson must show the acne on its left side only. The projector layout
// (`--present`) is shot at 1280x720 and 1920x1080, UI scale 1 and 2: the panels must use the window and every
// label must have the room its words need.
#include <gtest/gtest.h>

#include <fstream>

#include "support/test_support.h"
#include "viewer/viewer_test_util.h"

namespace rastray {
namespace {
using nlohmann::json;

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

// A lesson's first step as the viewer opens it: the lesson's own fields with its first step's over them.
json first_step(const json& lesson) {
  json state = lesson;
  state.erase("steps");
  if (lesson.contains("steps"))
    for (const auto& [key, value] : lesson["steps"][0].items()) state[key] = value;
  return state;
}

const json* panel_named(const json& sidecar, const std::string& name) {
  for (const json& p : sidecar["panels"])
    if (p["name"] == name) return &p;
  return nullptr;
}

TEST(ViewerLessons, EveryLessonOpensInItsOwnState) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  auto dir = test::temp_dir();
  std::string log;
  ASSERT_EQ(test::run_viewer("--lesson all --window 1280x720 --screenshot " + q(dir / "lesson.png"), log), 0) << log;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(test::asset("lessons")))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 14u);
  for (size_t i = 0; i < files.size(); ++i) {
    std::string stem = files[i].stem().string(), name = stem.substr(stem.find('_') + 1);
    const json file = json::parse(std::ifstream(files[i])), lesson = first_step(file);
    auto png = dir / ("lesson-" + name + ".png");
    ASSERT_TRUE(std::filesystem::exists(png)) << png;
    test::Screenshot shot = test::read_screenshot(png);
    const json& s = shot.sidecar;
    EXPECT_EQ(s["lesson"]["name"], name);
    EXPECT_EQ(s["lesson"]["index"], int(i));
    EXPECT_EQ(s["lesson"]["title"], lesson["title"]);
    EXPECT_EQ(s["lesson"]["step"], 1) << name;
    std::string tab = lesson.value("tab", "compare");
    EXPECT_EQ(s["tab"], tab.substr(0, tab.find(':'))) << name;
    if (tab.rfind("lab:", 0) == 0) {
      std::string page = tab.substr(4, tab.find(':', 4) - 4);
      EXPECT_EQ(s["lab"]["page"], page) << name;
      continue;
    }
    // The side-by-side tab: the lesson's renderers, both panels drawn and not blank, its diff mode.
    const json *left = panel_named(s, "left"), *right = panel_named(s, "right"), *diff = panel_named(s, "diff");
    ASSERT_TRUE(left && right && diff) << name;
    EXPECT_EQ((*left)["renderer"], lesson.value("left", "raster")) << name;
    EXPECT_EQ((*right)["renderer"], lesson.value("right", "raytrace")) << name;
    // Not blank: a picture has many colours; a cost view of the screen traversal one (every pixel costs the
    // same: the lesson's point), of any other at least two; a loop stepped less than a row in has drawn
    // next to nothing yet (ray_casting's first pixel), so only its panel is asked to be there.
    const bool flat_cost = lesson.value("show_left", "") == "cost";
    const bool first_pixels = lesson.value("step_outer", int64_t(-1)) >= 0 && lesson["step_outer"].get<int64_t>() < 160;
    EXPECT_GT(test::distinct_colours(shot.panel("left")), flat_cost || first_pixels ? 0u : 8u) << name;
    EXPECT_GT(test::distinct_colours(shot.panel("right")), flat_cost ? 1u : first_pixels ? 0u : 8u) << name;
    if (lesson.contains("step_outer")) {
      ASSERT_TRUE(s.contains("stepping")) << name;
      EXPECT_EQ(s["stepping"]["preset_outer_steps"], lesson["step_outer"]) << name;
    } else {
      EXPECT_TRUE((*left)["complete"].get<bool>() && (*right)["complete"].get<bool>()) << name;
    }
    if (name == "shadow_rays" || name == "shadow_map") {
      // The probe's shadow test at the pinned pixel, in each loop's own terms: the shadow ray from the point
      // rounded to float (within 5e-7 of it at a magnitude near 5) with t_min 0 (epsilon 0) against the
      // default's ray started off the surface by its error bound; the shadow-map lookup from the point itself
      // (offset 0, bias 0) against 1.5 texels off the surface with bias 0.002.
      const json &l = (*left)["probe"]["shadows"][0], &r = (*right)["probe"]["shadows"][0];
      ASSERT_TRUE(l["tested"].get<bool>() && r["tested"].get<bool>()) << name;
      if (name == "shadow_rays") {
        EXPECT_TRUE(l["by_ray"].get<bool>() && r["by_ray"].get<bool>());
        EXPECT_EQ(l["t_min"].get<double>(), 0.0);
        EXPECT_LT(l["offset"].get<double>(), 5e-7);
        // The pinned pixel is an acne pixel: the left's shadow ray hits the floor it starts on (primitive 0),
        // the right's (the default, started off the surface by the hit's error bound) reaches the light.
        EXPECT_FALSE(l["lit"].get<bool>());
        EXPECT_EQ(l["occluder"], 0);
        EXPECT_TRUE(r["lit"].get<bool>());
      } else {
        EXPECT_FALSE(l["by_ray"].get<bool>() || r["by_ray"].get<bool>());
        EXPECT_EQ(l["bias"].get<double>(), 0.0);
        EXPECT_EQ(l["normal_offset"].get<double>(), 0.0);
        EXPECT_EQ(r["normal_offset_texels"].get<double>(), 1.5);
        EXPECT_GT(r["normal_offset"].get<double>(), 0.0);
        EXPECT_GE(r["face"].get<int>(), 0);
      }
    }
    if (lesson.value("diff", "") == "shadows") {
      // The shadow lessons put the acne on their left side (epsilon 0; bias and normal offset 0): thousands of
      // pixels in shadow on the left only (measured 4 849 and 5 866 at 160x120), few on the right only.
      const json& k = (*diff)["shadows"];
      EXPECT_GE(k["left_only"].get<uint64_t>(), 1000u) << name;
      EXPECT_LE(k["right_only"].get<uint64_t>(), 100u) << name;
    }
  }
}

// A step opened in the viewer (--lesson-step) shows its call-out computed live from what the viewer shows, and
// it is the number `rastray lesson` computes headless for the handout: the acne count (the referee's classes
// of both final frames), the lab page's t and a stepping cursor's tests.
TEST(ViewerLessons, ALiveCalloutIsTheHandoutsNumber) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  auto dir = test::temp_dir();
  struct Case {
    std::string lesson;
    int step;
  };
  for (const Case& c : {Case{"shadow_rays", 2}, Case{"lines_2d", 1}, Case{"ray_casting", 3}}) {
    std::string log;
    auto png = dir / (c.lesson + ".png");
    ASSERT_EQ(test::run_viewer("--lesson " + c.lesson + " --lesson-step " + std::to_string(c.step) +
                                   " --window 1280x720 --screenshot " + q(png),
                               log),
              0)
        << log;
    const json s = test::read_screenshot(png).sidecar;
    auto r = test::run_cli("lesson " + c.lesson + " --out " + q(dir / c.lesson));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json handout = json::parse(std::ifstream(dir / c.lesson / "numbers.json"))["steps"][c.step - 1];
    EXPECT_EQ(s["lesson"]["step"], c.step) << c.lesson;
    ASSERT_TRUE(s["lesson"]["callout"]["number"].is_number()) << s["lesson"].dump();
    EXPECT_EQ(s["lesson"]["callout"]["number"].get<double>(), handout["callout"]["number"].get<double>()) << c.lesson;
    EXPECT_EQ(s["lesson"]["caption"], handout["caption"]) << c.lesson;
  }
}

struct Layout {
  std::string window;
  double ui_scale, min_share;
};

// The projector layout fills the window: the three panels' images take at least 60 % of it at UI scale 1
// (measured 65 % at 1280x720, 71 % at 1920x1080). At UI scale 2 the words are twice as tall and wide: a
// 1280x720 window is then a 640x360 one at scale 1, and the caption (in type down to 0.6 of the UI's), the
// labels and the box below leave the panels a quarter of it (measured 25 %; 52 % at 1920x1080). There the
// test holds them to what the words leave (20 %, 45 %) and checks that no height goes unused: the panels run
// from under their labels down to the box below, and across the window.
TEST(ViewerLessons, PresentFillsTheWindowAndEveryLabelFits) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  auto dir = test::temp_dir();
  for (const Layout& l : {Layout{"1280x720", 1, 0.60}, Layout{"1920x1080", 1, 0.60}, Layout{"1280x720", 2, 0.20},
                          Layout{"1920x1080", 2, 0.45}}) {
    std::string label = l.window + " at UI scale " + std::to_string(int(l.ui_scale));
    auto png = dir / ("present-" + l.window + "-" + std::to_string(int(l.ui_scale)) + ".png");
    std::string log;
    ASSERT_EQ(test::run_viewer("--lesson shadow_rays --present --window " + l.window + " --ui-scale " +
                                   std::to_string(l.ui_scale) + " --screenshot " + q(png),
                               log, "2000x1200"),
              0)
        << log;
    test::Screenshot shot = test::read_screenshot(png);
    const json& s = shot.sidecar;
    const double W = s["framebuffer"]["width"], H = s["framebuffer"]["height"];
    EXPECT_TRUE(s["present"].get<bool>());
    double area = 0, bottom = 0, across = 0;
    for (const json& p : s["panels"]) {
      const double x = p["x"], y = p["y"], w = p["width"], h = p["height"];
      EXPECT_GE(x, 0) << label;
      EXPECT_LE(x + w, W) << label;
      EXPECT_LE(y + h, H) << label;
      area += w * h;
      across += w;
      bottom = std::max(bottom, y + h);
    }
    EXPECT_GE(across, 0.9 * W) << label << ": the panels do not run across the window";
    EXPECT_GE(area / (W * H), l.min_share) << label << ": the panels take " << area / (W * H);
    // Every label has the height its wrapped words need, and the box with the probe and the stepping
    // controls is below the panels and inside the window, at least a few lines high.
    const json& layout = s["layout"];
    EXPECT_LE(layout["label_needed"].get<double>(), layout["label_height"].get<double>() + 0.5) << label;
    const json& below = layout["below"];
    EXPECT_GE(below["y"].get<double>(), bottom - 1) << label;
    // No height between the panels and the box unused but the separator's line and item spacing (ImGui's
    // 8 px each way at UI scale 1) and the panel's rounding to whole frame pixels (a few px).
    EXPECT_LE(below["y"].get<double>() - bottom, 16 * l.ui_scale + 10) << label;
    EXPECT_LE(below["y"].get<double>() + below["height"].get<double>(), H) << label;
    EXPECT_GE(below["height"].get<double>(), 0.15 * H) << label;
    // The frame takes the panels' shape: as many pixels as the scene's 160x120, give or take the rounding.
    const json& frame = layout["frame"];
    EXPECT_NEAR(frame[0].get<double>() * frame[1].get<double>(), 160.0 * 120, 0.03 * 160 * 120) << label;
  }
}

}  // namespace
}  // namespace rastray
