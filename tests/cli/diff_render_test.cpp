// rastray render and rastray diff: an image-diff assertion with exit codes 0 / 1 / 2.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

class CliDiff : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::temp_dir();
    auto r =
        test::run_cli("render " + q(test::asset("scenes/cornell_box.json")) +
                      " --renderer raytrace --size 64x64 --out " + q(dir / "a.png") + " --depth " + q(dir / "a.pfm"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run_cli("render " + q(test::asset("scenes/cornell_box.json")) + " --renderer raster --size 64x64 --out " +
                      q(dir / "b.png") + " --depth " + q(dir / "b.exr"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::filesystem::path dir;
};

TEST_F(CliDiff, SameImageExitsZero) {
  auto r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "a.png"));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST_F(CliDiff, DifferentImagesExitOneUnlessWithinTolerance) {
  // Raster (shadow map) and raytrace (shadow rays) differ at shadow edges and at the sphere's silhouette.
  auto r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "b.png") + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["pass"].get<bool>());
  r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "b.png") + " --tolerance 255");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST_F(CliDiff, DepthsAcrossFormatsAndAHeatmap) {
  auto r =
      test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "b.png") + " --depth-a " + q(dir / "a.pfm") +
                    " --depth-b " + q(dir / "b.exr") + " --tolerance 255 --out " + q(dir / "heat.png") + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["coverage_known"].get<bool>());
  EXPECT_EQ(j["coverage_mismatch"], 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "heat.png"));
}

TEST_F(CliDiff, BadInputExitsTwo) {
  std::ofstream(dir / "broken.png") << "not a png";
  auto r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "broken.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.png"), std::string::npos) << r.err;
  r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "missing.png"));
  EXPECT_EQ(r.exit_code, 2);
  // Different sizes are bad input too.
  auto small =
      test::run_cli("render " + q(test::asset("scenes/cornell_box.json")) + " --size 32x32 --out " + q(dir / "s.png"));
  ASSERT_EQ(small.exit_code, 0);
  r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "s.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("32x32"), std::string::npos) << r.err;
}

// A depth tolerance that is not a finite number >= 0 is bad input, not "depth not checked".
TEST_F(CliDiff, DepthToleranceMustBeANumber) {
  for (const char* bad : {"nan", "-1", "inf"}) {
    auto r = test::run_cli("diff " + q(dir / "a.png") + " " + q(dir / "a.png") + " --depth-a " + q(dir / "a.pfm") +
                           " --depth-b " + q(dir / "a.pfm") + " --depth-tolerance " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--depth-tolerance"), std::string::npos) << r.err;
  }
}

// render checks both outputs' folders before it renders: a --depth it cannot write leaves no --out behind.
TEST(CliRender, AnUnwritableDepthPathWritesNothing) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("render " + q(test::asset("scenes/cornell_box.json")) + " --size 32x32 --out " +
                         q(dir / "ok.png") + " --depth " + q(dir / "missing" / "d.pfm"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "ok.png"));
}

TEST(CliRender, WritesPngAndDepthOfTheRequestedSize) {
  auto dir = test::temp_dir();
  auto r =
      test::run_cli("render " + q(test::asset("scenes/textured_cube.json")) + " --renderer raster --size 80x60 --out " +
                    q(dir / "c.png") + " --depth " + q(dir / "c.pfm") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ImageRGBA8 png = read_png(dir / "c.png");
  EXPECT_EQ(png.width, 80);
  EXPECT_EQ(png.height, 60);
  DepthImage d = read_depth(dir / "c.pfm");
  EXPECT_EQ(d.width, 80);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["covered"].get<int>(), 0);
}

}  // namespace
}  // namespace rastray
