// rastray compare --three-way and the gl renderer by name on the command line.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(GlrefCli, ThreeWayWritesThreeImagesAndThreePairs) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare --three-way --size 96x72 --threads 2 --out \"" + dir.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"left.png", "right.png", "gl.png", "left_depth.pfm", "right_depth.pfm", "gl_depth.pfm",
                        "depth_diff.png", "depth_diff_left_right.png", "depth_diff_left_gl.png",
                        "depth_diff_right_gl.png", "side_by_side.png", "side_by_side_diffs.png", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  nlohmann::json s = read_json(dir / "summary.json");
  ASSERT_TRUE(s.contains("pairs"));
  ASSERT_EQ(s["pairs"].size(), 3u);
  const char* expected[3][2] = {{"raster", "raytrace"}, {"raster", "gl"}, {"raytrace", "gl"}};
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(s["pairs"][p]["a"], expected[p][0]);
    EXPECT_EQ(s["pairs"][p]["b"], expected[p][1]);
    EXPECT_TRUE(s["pairs"][p]["diff"].contains("coverage_mismatch"));
    EXPECT_TRUE(std::filesystem::exists(dir / s["pairs"][p]["image"].get<std::string>()));
  }
  // The left/right diff stays where the two-way compare puts it, and equals the first pair.
  EXPECT_EQ(s["diff"], s["pairs"][0]["diff"]);
  // The gl run reports what it got.
  ASSERT_TRUE(s["gl"].contains("notes"));
  std::string notes = s["gl"]["notes"].dump();
  for (const char* k : {"GL_RENDERER", "GL_VERSION", "32-bit float", "depth quantization"})
    EXPECT_NE(notes.find(k), std::string::npos) << k;
  EXPECT_NE(r.out.find("raster vs gl"), std::string::npos) << r.out;
}

TEST(GlrefCli, ThreeWayRefusesGlAsLeftOrRight) {
  auto r = test::run_cli("compare --three-way --left gl --size 32x24 --out \"" + test::temp_dir().string() + "\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--three-way"), std::string::npos) << r.err;
}

TEST(GlrefCli, RenderWithGl) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("render \"" + test::asset("scenes/default.json").string() +
                         "\" --renderer gl --size 64x48 --out \"" + (dir / "gl.png").string() + "\" --depth \"" +
                         (dir / "gl.pfm").string() + "\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["renderer"], "gl");
  EXPECT_GT(j["covered"].get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "gl.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "gl.pfm"));
}

}  // namespace
}  // namespace rastray
