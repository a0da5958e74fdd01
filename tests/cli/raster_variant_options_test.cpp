// The rasterizer's variant options on the command line: each reaches the renderer, a bad value is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

nlohmann::json compare(const std::string& scene, const std::string& options) {
  auto r = test::run_cli("compare " + q(test::asset("scenes/" + scene)) + " --json --out " + q(test::temp_dir()) + " " +
                         options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["diff"];
}

// --depth-format reaches the depth test: on near 1e-3 / far 1e6 float z loses the near quad (~530 pixels)
// to the far one, reversed float z keeps it. The default body decides near-ties exactly (0 mismatches); a
// variant body rounds, so reversed z keeps the few edge and depth-tie picks rounding makes (16 measured;
// 32 allowed), far below the 400 of float z.
TEST(CliRasterVariants, DepthFormatReachesTheDepthTest) {
  uint64_t eye = compare("stress/depth_range.json", "")["prim_mismatch"];
  uint64_t flat = compare("stress/depth_range.json", "--depth-format float")["prim_mismatch"];
  uint64_t reversed = compare("stress/depth_range.json", "--depth-format reversed")["prim_mismatch"];
  EXPECT_GE(flat, 400u);
  EXPECT_EQ(eye, 0u);
  EXPECT_LE(reversed, 32u);
}

// --affine moves the texture on the cube seen at an angle; --edge-functions fixed4 moves edges by up to 1/32
// pixel (a few coverage or primitive changes at 320x240); --no-top-left parses.
TEST(CliRasterVariants, AffineAndFixedPointChangeTheFrame) {
  double psnr = compare("textured_cube.json", "--size 160x120")["color"]["psnr"];
  double affine = compare("textured_cube.json", "--size 160x120 --affine")["color"]["psnr"];
  EXPECT_LT(affine, psnr - 3);
  nlohmann::json exact = compare("default.json", "--size 320x240"),
                 fixed4 = compare("default.json", "--size 320x240 --edge-functions fixed4");
  EXPECT_GT(fixed4["coverage_mismatch"].get<uint64_t>() + fixed4["prim_mismatch"].get<uint64_t>(),
            exact["coverage_mismatch"].get<uint64_t>() + exact["prim_mismatch"].get<uint64_t>());
  compare("default.json", "--size 64x48 --no-top-left --edge-functions fixed8 --depth-format int24");
}

TEST(CliRasterVariants, BadValuesExitTwoNamingTheOption) {
  for (const char* bad :
       {"--edge-functions fixed9", "--edge-functions Double", "--depth-format z16", "--depth-format"}) {
    auto r = test::run_cli(std::string("compare --size 32x32 --out ") + q(test::temp_dir()) + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    std::string option = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(r.err.find(option), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace rastray
