// The lessons: every file in assets/lessons reads, `view --lessons` lists them in order, and a bad lesson
// file is one clear line (exit 2) before any window opens.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <fstream>
#include <iterator>

#include "support/test_support.h"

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
  for (const auto& e : std::filesystem::directory_iterator(test::asset("lessons"))) files += e.path().extension() == ".json";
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
           Case{R"({"title": "no caption"})", "field \"caption\": expected two or three sentences"},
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
