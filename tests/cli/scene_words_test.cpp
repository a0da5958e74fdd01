// The console's words about what a run had: compare's "the scene has" / "left out" lines (a torus made of
// triangles is triangles, not a missing torus), and the accuracy plot's time axis, which names the threads
// the runs had (it used to say "2 threads" whatever --threads was).
#include <gtest/gtest.h>

#include <thread>

#include "cli/accuracy/timing.h"
#include "support/test_support.h"

namespace rastray {
namespace {

std::string line_starting(const std::string& out, const std::string& start) {
  const size_t at = out.find("\n  " + start);
  if (at == std::string::npos) return "";
  return out.substr(at + 3, out.find('\n', at + 1) - at - 3);
}

TEST(SceneWords, CompareNamesWhatTheSceneHasAndWhatIsLeftOut) {
  const auto dir = test::temp_dir();
  // The built-in scene: its torus is a mesh of 4 096 triangles, so no root finding, and the line says why.
  test::CommandResult r = test::run_cli("compare --size 64x48 --out \"" + (dir / "a").string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("skipped:"), std::string::npos) << r.out;
  const std::string has = line_starting(r.out, "the scene has: "), left_out = line_starting(r.out, "left out: ");
  EXPECT_NE(has.find("4 098 triangles in 2 objects"), std::string::npos) << has;
  EXPECT_NE(has.find("1 sphere"), std::string::npos) << has;
  EXPECT_NE(has.find("no analytic shapes"), std::string::npos) << has;
  EXPECT_NE(has.find("1 light, 1 casting shadows"), std::string::npos) << has;
  EXPECT_NE(left_out.find("root finding (no torus, cylinder or capsule given as an equation; a curved mesh is "
                          "triangles)"),
            std::string::npos)
      << left_out;
  EXPECT_EQ(left_out.find("shadows"), std::string::npos) << left_out;

  // torus.json: two tori solved as quartics; root finding is not left out.
  r = test::run_cli("compare \"" + test::asset("scenes/torus.json").string() + "\" --size 64x48 --out \"" +
                    (dir / "b").string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(line_starting(r.out, "the scene has: ").find("2 analytic tori"), std::string::npos) << r.out;
  EXPECT_EQ(line_starting(r.out, "left out: ").find("root finding"), std::string::npos) << r.out;
}

TEST(SceneWords, TheAccuracyPlotNamesTheThreadsItRanWith) {
  EXPECT_EQ(cli::run_time_label(1), "run time (ms, 1 thread; median, bar: interquartile range of interleaved runs)");
  EXPECT_NE(cli::run_time_label(3).find("ms, 3 threads;"), std::string::npos);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_NE(cli::run_time_label(0).find(std::to_string(cores) + (cores == 1 ? " thread" : " threads") + ", all cores"),
            std::string::npos)
      << cli::run_time_label(0);
  EXPECT_EQ(cli::run_time_label(4, "run time of the shapes alone", false),
            "run time of the shapes alone (ms, 4 threads)");
}

}  // namespace
}  // namespace rastray
