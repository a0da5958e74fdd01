// The lessons: every file in assets/lessons reads, `view --lessons` lists them in order, and a bad lesson
// file is one clear line (exit 2) before any window opens.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "support/test_support.h"
#include "viewer/viewer.h"

namespace rastray {
namespace {

// Appended piece by piece: "\"" + p.string() + "\"" trips a false -Wrestrict in g++ 12 at -O3.
std::string q(const std::filesystem::path& p) {
  std::string quoted = "\"";
  quoted += p.string();
  quoted += '"';
  return quoted;
}

TEST(CliLessons, ListsEveryLessonInTheLecturesOrder) {
  auto r = test::run_cli("view --lessons");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::asset("lessons")))
    files += e.path().extension() == ".json";
  EXPECT_GE(files, 14u);
  EXPECT_EQ(size_t(std::count(r.out.begin(), r.out.end(), '\n')), files) << r.out;
  // The lecture's order: ray casting first, shadows before the loop inversion, the catalogue after.
  size_t cast = r.out.find("ray_casting"), shadow = r.out.find("shadow_rays"), loops = r.out.find("loop_inversion"),
         one_d = r.out.find("intervals_1d"), surfaces = r.out.find("higher_order");
  ASSERT_NE(cast, std::string::npos);
  EXPECT_LT(cast, shadow);
  EXPECT_LT(shadow, loops);
  EXPECT_LT(loops, one_d);
  EXPECT_LT(one_d, surfaces);
}

TEST(CliLessons, AnUnknownLessonNamesTheChoices) {
  auto r = test::run_cli("view --lesson nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("rastray: --lesson nope: no such lesson (expected one of ray_casting, ", 0), 0u) << r.err;
}

// An instructor's own lesson file, given by its path: each mistake is one line naming the file and the field.
TEST(CliLessons, ABadLessonFileIsOneLineNamingTheField) {
  auto dir = test::temp_dir();
  struct Case {
    std::string text, err;
  };
  for (const Case& c : {
           Case{R"({"caption": "x", "colour": 1})", "unknown field \"colour\""},
           Case{R"({"title": "no caption"})", "field \"caption\": expected one or two sentences"},
           Case{R"({"caption": "x", "tab": "lab:nowhere"})", "field \"tab\": expected a lab page"},
           Case{R"({"caption": "x", "left": "rasterise"})", "field \"left\": expected a renderer"},
           Case{R"({"caption": "x", "left_set": ["shadow-epsilon=-1"]})", "\"left_set\" shadow-epsilon=-1: expected"},
           Case{R"({"caption": "x", "size": "0x0"})", "field \"size\": expected WxH"},
           Case{R"({"caption": "x", "scene": "nowhere.json"})", "field \"scene\": expected a scene file"},
           Case{R"({"caption": "x", "probe": [1]})", "field \"probe\": expected [X, Y]"},
           Case{R"({"caption": "x", "camera": {"roll": 3}})", "field \"camera\": expected yaw, pitch or zoom"},
           Case{R"({"caption": )", "not JSON"},
           // Numbers no double holds: before, exit 1 and the JSON library's message, naming neither file nor field.
           Case{R"({"caption": "x", "camera": {"yaw": 1e400}})",
                "field \"camera.yaw\": the number 1e400 is out of range, expected a finite number"},
           Case{R"({"caption": "x", "probe": [3, -1e400]})", "field \"probe[1]\": the number -1e400 is out of range"},
           Case{R"({"caption": "x", "structure": 1e999})", "field \"structure\": the number 1e999"},
       }) {
    auto file = dir / "my_lesson.json";
    std::ofstream(file) << c.text;
    auto r = test::run_cli("view --lesson " + q(file));
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.err), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A lesson of steps: each mistake in a step is one line naming the file, the step (from 1) and the field.
TEST(CliLessons, ABadStepIsOneLineNamingTheStepAndTheField) {
  auto dir = test::temp_dir();
  struct Case {
    std::string text, err;
  };
  const std::string ok = R"({"caption": "a"})";
  for (
      const Case& c : {
          Case{R"({"steps": []})", "field \"steps\": expected an array of one or more step objects"},
          Case{R"({"steps": [3]})", "step 1: expected an object of the fields the step changes"},
          Case{R"({"caption": "x", "steps": [{"caption": "a"}]})", "field \"caption\": with \"steps\""},
          Case{R"({"steps": [{"caption": "a"}, {"colour": 1, "caption": "b"}]})", "step 2: unknown field \"colour\""},
          Case{R"({"steps": [{"caption": "a"}, {"probe": [1], "caption": "b"}]})", "step 2: field \"probe\""},
          Case{R"({"steps": [{"caption": "a"}, {}]})", "step 2: field \"caption\": expected one or two sentences"},
          Case{R"({"steps": [{"caption": "a", "callout": {"value": "diff.nope", "words": "w"}}]})",
               "step 1: field \"callout\": expected \"value\": a quantity of rastray compare's summary.json"},
          Case{R"({"steps": [{"caption": "a", "callout": {"value": "diff.prim_mismatch"}}]})",
               "step 1: field \"callout\": expected \"value\" (the quantity) and \"words\""},
          Case{
              R"({"steps": [{"caption": "a", "callout": {"value": "diff.prim_mismatch", "words": "w", "before": true}}]})",
              "step 1: field \"callout\": \"before\" needs the step before to call out the same quantity"},
          Case{R"({"steps": [{"caption": "a {diff.nope} b"}]})",
               "step 1: field \"caption\": expected {QUANTITY}: a quantity"},
          Case{R"({"steps": [{"caption": "a {diff.prim_mismatch b"}]})",
               "step 1: field \"caption\": expected each number it quotes as {QUANTITY}, with its braces matched"},
          Case{
              R"({"steps": [{"caption": "a", "step_outer": 5, "callout": {"value": "diff.prim_mismatch", "words": "w"}}]})",
              "step 1: field \"callout\": expected \"value\": while stepping, a cursor's quantity"},
          Case{R"({"steps": [{"caption": "a", "highlight": {"class": "acne"}}]})",
               "step 1: field \"highlight\": expected \"class\": one of fill_rule_edge, "},
          Case{R"({"steps": [{"caption": "a", "handles": {"p": [1, 2]}}]})",
               "step 1: field \"handles\": expected no handles outside a lab page"},
          // A field set at the top and wrong is named without a step: it is the lesson's, not a step's.
          Case{R"({"left": "rasterise", "steps": [{"caption": "a"}]})", "l.json: field \"left\": expected a renderer"},
      }) {
    auto file = dir / "l.json";
    std::ofstream(file) << c.text;
    auto v = test::run_cli("view --lesson " + q(file));
    EXPECT_EQ(v.exit_code, 2) << c.text;
    EXPECT_NE(v.err.find(file.string()), std::string::npos) << v.err;
    EXPECT_NE(v.err.find(c.err), std::string::npos) << c.text << "\n" << v.err;
    EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 1) << v.err;
  }
}

// `rastray lessons` lists every lesson with its steps; walking them all (Page Down through the lessons, the
// arrows through their steps) reaches every page of the intersection lab, in the lab's (the lecture's) order.
TEST(CliLessons, TheWalkReachesEveryLabPageInTheLecturesOrder) {
  auto r = test::run_cli("lessons --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no lesson of assets/lessons left out
  nlohmann::json list = nlohmann::json::parse(r.out);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::asset("lessons")))
    files += e.path().extension() == ".json";
  ASSERT_EQ(list.size(), files);
  std::vector<std::string> seen;
  for (const auto& l : list) {
    EXPECT_GE(l["steps"].get<int>(), 1);
    EXPECT_EQ(l["tabs"].size(), l["steps"].get<size_t>());
    for (const auto& tab : l["tabs"]) {
      std::string t = tab;
      if (t.rfind("lab:", 0) == 0 && std::find(seen.begin(), seen.end(), t.substr(4)) == seen.end())
        seen.push_back(t.substr(4));
    }
  }
  std::vector<std::string> pages(viewer::kLabPages.begin(), viewer::kLabPages.end());
  EXPECT_EQ(seen, pages);
  // The plain list: one line a lesson, its number, name and steps.
  auto plain = test::run_cli("lessons");
  EXPECT_EQ(size_t(std::count(plain.out.begin(), plain.out.end(), '\n')), files);
  EXPECT_NE(plain.out.find(" 3  shadow_rays           4 steps"), std::string::npos) << plain.out;
}

// The shadow lesson pins an acne pixel (the left in shadow, the right lit, the referee's class acne), its
// call-out counts the acne with the step before's count first, and a caption's {QUANTITY} is the frame's.
TEST(CliLessons, TheShadowLessonPinsAnAcnePixelAndItsNumbersComeFromTheFrames) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("lesson shadow_rays --out " + q(dir / "h"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json n = nlohmann::json::parse(std::ifstream(dir / "h" / "numbers.json"));
  ASSERT_EQ(n["steps"].size(), 4u);
  const nlohmann::json& first = n["steps"][0];
  bool acne_probe = false;
  for (const auto& f : first["facts"])
    acne_probe =
        acne_probe || (f.get<std::string>().find("in shadow; right primitive 0") != std::string::npos &&
                       f.get<std::string>().find("lit; referee: shadow_acne, right_right") != std::string::npos);
  EXPECT_TRUE(acne_probe) << first["facts"].dump();
  // Step 2 counts the acne, step 3 (epsilon 1e-4) says the count before it and its own.
  const double acne = n["steps"][1]["numbers"]["mismatch_classes"]["shadow_acne"],
               after = n["steps"][2]["callout"]["number"];
  EXPECT_GT(acne, 1000);
  EXPECT_EQ(n["steps"][1]["callout"]["number"].get<double>(), acne);
  EXPECT_LT(after, acne / 100);
  EXPECT_NE(n["steps"][2]["callout"]["text"].get<std::string>().find(" → "), std::string::npos);
  // ray_casting's third step quotes how far the loops are, from the cursors.
  auto c = test::run_cli("lesson ray_casting --out " + q(dir / "c"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  nlohmann::json rc = nlohmann::json::parse(std::ifstream(dir / "c" / "numbers.json"));
  const nlohmann::json& third = rc["steps"][2];
  EXPECT_EQ(third["numbers"]["left"]["step"]["outer"], 9600);
  EXPECT_EQ(
      third["caption"].get<std::string>().rfind("Both loops stopped after 9\u202f600 of the 19\u202f200 pixels", 0), 0u)
      << third["caption"];
}

// A lesson whose scene file is broken: one line naming the lesson file, its field and the scene's own error,
// exit 2, before any window (with or without --screenshot). Before, the viewer printed the error and then
// showed the lesson without a scene, and with --screenshot waited 600 s for renders that never came.
TEST(CliLessons, ALessonWithABrokenSceneIsOneLineAndExit2) {
  auto dir = test::temp_dir();
  std::ofstream(dir / "broken.json") << R"({"camera": {"eye": [0, 0, 3], "target": )";
  std::ofstream(dir / "l.json") << R"({"caption": "x", "scene": ")" << (dir / "broken.json").string() << R"("})";
  for (const std::string& extra : {std::string(), " --screenshot " + q(dir / "shot.png")}) {
    auto r = test::run_cli("view --lesson " + q(dir / "l.json") + extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(
        r.err.rfind(
            "rastray: " + (dir / "l.json").string() + ": field \"scene\": " + (dir / "broken.json").string() + ":", 0),
        0u)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "shot.png"));
  }
}

// The same in a real X server (the viewer's own path): the window never opens, the run ends at once.
TEST(CliLessons, ALessonWithABrokenSceneEndsTheViewerUnderX) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  auto dir = test::temp_dir();
  std::ofstream(dir / "broken.json") << "{";
  std::ofstream(dir / "l.json") << R"({"caption": "x", "scene": ")" << (dir / "broken.json").string() << R"("})";
  // `timeout`: before the fix the interactive viewer stayed open for good.
  std::string cmd = "timeout 120 xvfb-run -a -s \"-screen 0 1280x720x24\" \"" + std::string(RASTRAY_CLI) +
                    "\" view --lesson " + q(dir / "l.json") + " 2>" + q(dir / "err") + " >/dev/null </dev/null";
  int status = std::system(cmd.c_str());
  std::ifstream in(dir / "err");
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 2) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("field \"scene\""), std::string::npos) << err;
}

}  // namespace
}  // namespace rastray
