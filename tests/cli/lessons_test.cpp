// The lessons: every file in assets/lessons reads, `view --lessons` lists them in order, and a bad lesson
// file is one clear line (exit 2) before any window opens.
#include <gtest/gtest.h>

#include <fstream>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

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

}  // namespace
}  // namespace rastray
