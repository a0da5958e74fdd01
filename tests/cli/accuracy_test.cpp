// rastray accuracy and the mismatch classes of rastray compare.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

TEST(CliAccuracy, EveryVariantMeasuredAndTheSweepFindsAcne) {
  auto dir = test::temp_dir();
  // 3 rounds keep the test quick (the default runs up to 15, until each variant's range is small).
  auto r = test::run_cli("accuracy --size 96x72 --rounds 3 --out " + q(dir) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out.substr(r.out.find('{'), r.out.rfind('}') - r.out.find('{') + 1));
  ASSERT_GE(j["variants"].size(), 20u);
  // The rasterizer's pixel-loop variants are among the rows.
  std::set<std::string> labels;
  for (const auto& v : j["variants"]) labels.insert(v["label"].get<std::string>());
  for (const char* label : {"raster float edges", "raster fixed4", "raster fixed8", "raster top-left off",
                            "raster affine", "raster z float", "raster z reversed", "raster z 24-bit"})
    EXPECT_TRUE(labels.count(label)) << label;
  // Each time is the median of interleaved runs, with its range: min <= q1 <= median <= q3 <= max, 3 runs at least.
  for (const auto& v : j["variants"]) {
    const auto& t = v["time_range_s"];
    const std::string label = v["label"];
    ASSERT_TRUE(t.is_object()) << label;
    EXPECT_GE(t["runs"].get<int>(), 3) << label;
    EXPECT_EQ(v["time_s"].get<double>(), t["median"].get<double>()) << label;
    EXPECT_GT(t["min"].get<double>(), 0) << label;
    EXPECT_LE(t["min"].get<double>(), t["q1"].get<double>()) << label;
    EXPECT_LE(t["q1"].get<double>(), t["median"].get<double>()) << label;
    EXPECT_LE(t["median"].get<double>(), t["q3"].get<double>()) << label;
    EXPECT_LE(t["q3"].get<double>(), t["max"].get<double>()) << label;
  }
  EXPECT_TRUE(j["timing"]["rule"].is_string());
  for (const char* f : {"accuracy.json", "accuracy.csv"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The CSV has the range too.
  std::ifstream csv(dir / "accuracy.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("label,renderer,time_s,time_q1_s,time_q3_s,time_min_s,time_max_s,time_runs,", 0), 0u) << header;
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir / "accuracy.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "accuracy_tolerance.png"));
  }
  // The reference configuration measured against itself is exact.
  const auto& first = j["variants"][0];
  EXPECT_EQ(first["label"], "rt watertight f64");
  EXPECT_EQ(first["coverage_mismatch"], 0);
  EXPECT_EQ(first["prim_mismatch"], 0);
  // Epsilon 0 lets shadow rays hit their own surface (acne); 1e-3 does not; 0.3 starts to leak light.
  const auto& eps = j["tolerance_sweep"]["epsilon"];
  EXPECT_GT(eps.front()["darker"].get<int>(), 10 * std::max(1, eps[5]["darker"].get<int>()));
  EXPECT_EQ(eps[5]["epsilon"], 1e-3);
}

// --rounds below 3 would give no range: refused before anything runs, one line naming the option.
TEST(CliAccuracy, TooFewRoundsRefused) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("accuracy --size 16x12 --rounds 2 --out " + q(dir / "acc"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rounds"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "acc"));
}

// Each class where its cause is: the default loops decide near-ties exactly, so the edge and depth classes
// come from the variants that round (float edge functions, no top-left rule).
TEST(CliCompareClasses, EachSceneShowsItsCause) {
  struct Case {
    std::string scene, options, expected_class;
  };
  for (const Case& c : {Case{"stress/pixel_centre_grid.json", "--edge-functions float", "edge_rounding"},
                        Case{"stress/pixel_centre_grid.json", "--no-top-left", "fill_rule_edge"},
                        Case{"cornell_box.json", "--size 160x120", "tessellation"},
                        Case{"cornell_box.json", "--size 160x120", "shadow_edge"}}) {
    auto dir = test::temp_dir();
    auto r = test::run_cli("compare " + q(test::asset("scenes/" + c.scene)) + " " + c.options + " --json --out " + q(dir));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["mismatch_classes"][c.expected_class].get<int>(), 0) << c.scene << " " << c.expected_class;
    EXPECT_TRUE(std::filesystem::exists(dir / "mismatch_classes.png"));
  }
}

// Shadow rays from the surface itself (epsilon 0) shadow the lit floor: the exact shadow rays call it acne
// and find the raycaster (the right side) wrong, not the shadow map.
TEST(CliCompareClasses, ShadowAcneIsFoundOnTheSideThatHasIt) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare " + q(test::asset("scenes/stress/shadow_acne.json")) +
                         " --size 160x120 --shadow-epsilon 0 --json --out " + q(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["mismatch_classes"];
  EXPECT_GT(j["shadow_acne"].get<int>(), 1000);
  EXPECT_EQ(j["light_leak"].get<int>(), 0);
  EXPECT_GT(j["shadow_wrong_side"]["right"].get<int>(), 100 * std::max(1, j["shadow_wrong_side"]["left"].get<int>()));
  EXPECT_FALSE(j.contains("shadow_tolerance"));
}

}  // namespace
}  // namespace rastray
