// Every lesson in a real X server, at 1280x720 and 1920x1080, in the normal and the projector layout (one
// viewer run for the four, `--lesson all --screenshot-layouts ...`, shared by both tests). The first test
// reads the projector layout's geometry
// the viewer reports in the sidecar (every run of text drawn with its rectangle, its font's pixel height and
// whether it was cut; every window or column whose content overflowed; every panel's box and picture), not
// the pixels:
//   - body text at least 2.8 % of the window's height (20 px at 720, 30 px at 1080), call-outs at least 5 %;
//   - no text cut by its clip rectangle, no content overflowing its window, no two texts overlapping, none
//     outside the window or over a panel's picture;
//   - the three panels' boxes at least half the window, each picture the frame as rendered (the lesson's or
//     the scene's size), scaled alike and filling its box one way;
//   - the loops' subtitles ("triangle → pixel", "pixel → triangle") kept, and every figure with a number
//     given a unit and a sentence saying what it counts.
// The second holds the numbers: the same in all four layouts, and the command line's (lesson_numbers.h).
#include <gtest/gtest.h>

#include <fstream>

#include "common/scene/load/scene_loader.h"
#include "viewer/lesson_numbers.h"
#include "viewer/lesson_shots.h"

namespace rastray {
namespace {
using nlohmann::json;

constexpr double kBodyShare = 0.028, kCalloutShare = 0.05, kPanelShare = 0.5;

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

// A lesson's first step as the viewer opens it: the lesson's own fields with its first step's over them.
json first_step(const json& lesson) {
  json state = lesson;
  state.erase("steps");
  if (lesson.contains("steps"))
    for (const auto& [key, value] : lesson["steps"][0].items()) state[key] = value;
  return state;
}

TEST(ViewerLessons, EveryLessonOpensInItsOwnState) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  const auto dir = test::shared_lesson_shots();  // every lesson's first step, shot once for these tests
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(test::asset("lessons")))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 14u);
  for (size_t i = 0; i < files.size(); ++i) {
    std::string stem = files[i].stem().string(), name = stem.substr(stem.find('_') + 1);
    const json file = json::parse(std::ifstream(files[i])), lesson = first_step(file);
    const test::Screenshot shot = test::lesson_shot(dir, name, "1280x720");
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
    const json *left = test::panel_named(s, "left"), *right = test::panel_named(s, "right"), *diff = test::panel_named(s, "diff");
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

struct Box {
  double x, y, w, h;
  explicit Box(const json& j) : x(j["x"]), y(j["y"]), w(j["width"]), h(j["height"]) {}
  bool overlaps(const Box& o) const { return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h; }
  bool inside(const Box& o, double slack = 0.5) const {
    return x >= o.x - slack && y >= o.y - slack && x + w <= o.x + o.w + slack && y + h <= o.y + o.h + slack;
  }
};

// The words without their spacing: spaces, and the narrow no-break spaces between thousands (U+202F, which
// draws no glyph, so the sidecar's runs, rebuilt from the glyphs drawn, may not have it).
std::string squeeze(std::string s) {
  for (size_t at; (at = s.find("\u202F")) != std::string::npos;) s.erase(at, std::string("\u202F").size());
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

// The frame size a lesson's panels must show: its own, or its scene's camera's.
std::pair<int, int> lesson_frame(const json& lesson) {
  if (lesson.contains("size")) {
    const std::string s = lesson["size"];
    return {std::stoi(s), std::stoi(s.substr(s.find('x') + 1))};
  }
  const std::string scene = lesson.value("scene", "default");
  const auto beside = test::asset("lessons/" + scene);  // a lesson's scene path: its folder first, then scenes/
  const Scene loaded = scene == "default"                      ? default_scene()
                       : std::filesystem::exists(beside) ? load_scene(beside)
                                                              : load_scene(test::asset("scenes/" + scene));
  return {loaded.camera.width, loaded.camera.height};
}

void check_text(const json& s, double W, double H, const std::string& where) {
  const json& runs = s["text"]["runs"];
  ASSERT_FALSE(runs.empty()) << where;
  const Box window(json{{"x", 0}, {"y", 0}, {"width", W}, {"height", H}});
  for (size_t i = 0; i < runs.size(); ++i) {
    const json& r = runs[i];
    const std::string text = r["text"];
    EXPECT_GE(r["font_px"].get<double>(), kBodyShare * H) << where << ": \"" << text << "\" is too small";
    EXPECT_FALSE(r["clipped"].get<bool>()) << where << ": \"" << text << "\" is cut";
    EXPECT_TRUE(Box(r).inside(window)) << where << ": \"" << text << "\" leaves the window";
    for (size_t j = i + 1; j < runs.size(); ++j)
      EXPECT_FALSE(Box(r).overlaps(Box(runs[j])))
          << where << ": \"" << text << "\" overlaps \"" << runs[j]["text"].get<std::string>() << "\"";
  }
  for (const json& w : s["text"]["overflow"]["windows"]) ADD_FAILURE() << where << ": overflows: " << w.dump();
  for (const json& t : s["text"]["overflow"]["tables"]) ADD_FAILURE() << where << ": a column overflows: " << t.dump();
}

// The call-outs in large type: each column's headline, drawn whole in runs of at least 5 % of the height.
void check_callouts(const json& s, double H, bool compare_tab, const std::string& where) {
  std::string big;
  size_t big_runs = 0;
  for (const json& r : s["text"]["runs"])
    if (r["font_px"].get<double>() >= kCalloutShare * H) {
      big += squeeze(r["text"]);
      ++big_runs;
    }
  if (!compare_tab) {  // a lab page: its answer
    EXPECT_GE(big_runs, 1u) << where << ": no call-out";
    return;
  }
  for (const char* column : {"left", "right", "diff"}) {
    const std::string text = s["columns"][column]["callout"]["text"];
    EXPECT_NE(big.find(squeeze(text)), std::string::npos)
        << where << ": the " << column << " call-out \"" << text << "\" is not in large type";
  }
}

void check_panels(const json& s, const json& lesson, double W, double H, const std::string& where) {
  const auto [fw, fh] = lesson_frame(lesson);
  double boxes = 0, scale = -1;
  for (const json& p : s["panels"]) {
    const Box box(p["box"]), image(p);
    boxes += box.w * box.h;
    EXPECT_EQ(p["frame_width"].get<int>(), fw) << where;
    EXPECT_EQ(p["frame_height"].get<int>(), fh) << where;
    EXPECT_TRUE(image.inside(box, 1)) << where << ": the picture leaves its box";
    // Fills its box one way (the other letterboxed), within the rounding to whole pixels.
    EXPECT_TRUE(std::abs(image.w - box.w) <= 2 || std::abs(image.h - box.h) <= 2) << where << ": " << p.dump();
    if (scale < 0) scale = p["scale"];
    EXPECT_NEAR(p["scale"].get<double>(), scale, 1e-9) << where << ": the panels are scaled differently";
    for (const json& r : s["text"]["runs"])
      EXPECT_FALSE(Box(r).overlaps(image)) << where << ": \"" << r["text"].get<std::string>() << "\" over a picture";
    // The loop's subtitle stays: the lecture's "triangle → pixel" or "pixel → triangle".
    if (p["name"] == "diff") continue;
    bool subtitle = false;
    for (const json& r : s["text"]["runs"]) {
      const std::string t = r["text"];
      subtitle =
          subtitle ||
          ((t.find("pixel → triangle") != std::string::npos || t.find("triangle → pixel") != std::string::npos) &&
           Box(r).overlaps(Box(json{{"x", box.x}, {"y", 0}, {"width", box.w}, {"height", H}})));
    }
    EXPECT_TRUE(subtitle) << where << ": the " << p["name"].get<std::string>() << " loop's subtitle is gone";
  }
  EXPECT_GE(boxes / (W * H), kPanelShare) << where << ": the panels' boxes take " << boxes / (W * H);
  EXPECT_EQ(s["layout"]["frame"][0].get<int>(), fw) << where;
}

void check_facts(const json& s, const std::string& where) {
  for (const char* column : {"left", "right", "diff"})
    for (const json& f : s["columns"][column]["facts"]) {
      if (!f["value"].is_number()) continue;
      EXPECT_FALSE(f["unit"].get<std::string>().empty()) << where << ": \"" << f["text"] << "\" has no unit";
      EXPECT_FALSE(f["tooltip"].get<std::string>().empty()) << where << ": \"" << f["text"] << "\" has no tooltip";
    }
}

TEST(ViewerLessons, PresentTypeFitsTheRoomAtBothSizes) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  const auto dir = test::shared_lesson_shots();
  const std::vector<std::string> sizes = {"1280x720", "1920x1080"};
  const std::vector<test::LessonFile> lessons = test::lesson_files();
  ASSERT_GE(lessons.size(), 14u);
  for (const test::LessonFile& lesson : lessons)
    for (const std::string& size : sizes) {
      const std::string where = lesson.name + " at " + size;
      const test::Screenshot shot = test::lesson_shot(dir, lesson.name, size + "-present");
      const json& s = shot.sidecar;
      const double W = s["framebuffer"]["width"], H = s["framebuffer"]["height"];
      EXPECT_EQ(std::to_string(int(W)) + "x" + std::to_string(int(H)), size);
      EXPECT_TRUE(s["present"].get<bool>()) << where;
      EXPECT_GE(s["type"]["body_px"].get<double>(), kBodyShare * H) << where;
      EXPECT_GE(s["type"]["callout_px"].get<double>(), kCalloutShare * H) << where;
      EXPECT_NE(s["type"]["font"], "ProggyClean (built in)")
          << where
          << ": no TrueType font, the bitmap one scaled (apt-get install fonts-dejavu-core fonts-dejavu-extra)";
      check_text(s, W, H, where);
      const bool compare_tab = s["tab"] == "compare";
      check_callouts(s, H, compare_tab, where);
      if (!compare_tab) continue;
      EXPECT_TRUE(s["layout"]["present"].get<bool>()) << where;
      check_panels(s, first_step(lesson.json), W, H, where);
      check_facts(s, where);
    }
}

// What a shot says, with what only the layout changes left out: where things are, which facts were drawn,
// and where the probe's facts are (in the columns in the projector layout, in the readout below the panels
// in the normal one; their numbers are in "values" in both).
json numbers_of(const json& s) {
  json columns = s["columns"];
  for (auto& [name, column] : columns.items()) {
    json facts = json::array();
    for (json f : column["facts"]) {
      f.erase("drawn");
      if (f["key"].get<std::string>().find(".probe.") == std::string::npos) facts.push_back(f);
    }
    column["facts"] = facts;
  }
  json referee = s["panels"][2].value("referee", json());
  if (!referee.is_null()) referee.erase("seconds");
  return {{"values", s["numbers"]["values"]},
          {"columns", columns},
          {"frame", s["layout"]["frame"]},
          {"cli", s["cli"]},
          {"camera", s["camera"]},
          {"report", s["panels"][2].value("report", json())},
          {"referee", referee}};
}

// The projector never changes a number: every count, verdict and call-out of every lesson is the same in the
// normal and the projector layout at 1280x720 and 1920x1080 (one render, four layouts), and each is the
// number `rastray compare` (or `rastray step`, for a lesson stopped mid-loop) gives with the lesson's settings.
TEST(ViewerLessons, NumbersAreTheSameInEveryLayoutAndAreTheClis) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  const auto dir = test::shared_lesson_shots();
  const auto cli_dir = test::temp_dir();
  size_t lessons_compared = 0;
  for (const test::LessonFile& lesson : test::lesson_files()) {
    const test::Screenshot first = test::lesson_shot(dir, lesson.name, "1280x720");
    if (first.sidecar["tab"] != "compare") continue;  // a lab page: lab_test holds its numbers to the library
    const json want = numbers_of(first.sidecar);
    ASSERT_FALSE(want["values"].empty()) << lesson.name;
    for (const std::string& layout : {"1280x720-present", "1920x1080", "1920x1080-present"}) {
      const json got = numbers_of(test::lesson_shot(dir, lesson.name, layout).sidecar);
      for (const auto& [part, value] : want.items())
        EXPECT_EQ(got[part], value) << lesson.name << " at " << layout << ": the " << part << " changed";
    }
    // Cost views share one scale, the larger maximum (as compare's two cost images), so a colour is the same
    // work on both sides (acceleration, culling).
    const json& v = want["values"];
    if (v.contains("left.cost.scale") && v.contains("right.cost.scale")) {
      const uint64_t top = std::max(v["left.cost.max"].get<uint64_t>(), v["right.cost.max"].get<uint64_t>());
      EXPECT_EQ(v["left.cost.scale"].get<uint64_t>(), top) << lesson.name;
      EXPECT_EQ(v["right.cost.scale"].get<uint64_t>(), top) << lesson.name;
    }
    // Stopped where the two loops share no drawn pixel yet (loop_inversion): nothing compared is not agreement.
    if (want["values"].value("diff.drawn", -1) == 0)
      EXPECT_EQ(want["columns"]["diff"]["callout"]["text"], "no pixel drawn by both yet") << lesson.name;
    const size_t compared = test::expect_numbers_are_the_clis(first.sidecar, cli_dir, lesson.name);
    EXPECT_GE(compared, 4u) << lesson.name << ": too few numbers held to the command line";
    std::printf("%s: %zu numbers, the command line's\n", lesson.name.c_str(), compared);
    ++lessons_compared;
  }
  EXPECT_GE(lessons_compared, 10u);
}

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

// `rastray view --present` without a lesson presents (it used to open the normal layout, so P had to be
// pressed twice: once to undo the flag nothing had applied, once to present): the built-in scene in the
// projector layout, at the frame size it was given, in the room's type.
TEST(ViewerLessons, PresentWorksWithoutALesson) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  const auto png = test::temp_dir() / "present.png";
  std::string log;
  ASSERT_EQ(test::run_viewer("--present --size 160x120 --window 1280x720 --screenshot \"" + png.string() + "\"", log,
                             "2000x1200"),
            0)
      << log;
  const json s = test::read_screenshot(png).sidecar;
  EXPECT_TRUE(s["present"].get<bool>());
  EXPECT_TRUE(s["layout"]["present"].get<bool>());
  EXPECT_EQ(s["layout"]["frame"], json({160, 120}));
  const double H = s["framebuffer"]["height"];
  EXPECT_GE(s["type"]["body_px"].get<double>(), kBodyShare * H);
  check_text(s, s["framebuffer"]["width"], H, "--present alone");
}

}  // namespace
}  // namespace rastray
