// --left-set / --right-set: one renderer with two settings side by side. The case: the raycaster with
// shadow epsilon 0 on the left and 1e-4 on the right shows the acne on the left only; and each side's stages
// in summary.json add up to its time.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

nlohmann::json compare_json(const std::string& scene, const std::string& options) {
  auto r = test::run_cli("compare " + q(test::asset(scene)) + " --json --out " + q(test::temp_dir()) + " " + options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

// shadow_acne.json at 160x120: epsilon 0 leaves 4 579 acne pixels on the left (measured), all wrong against
// the exact shadow rays, and none on the right. 1 000 is far below the one and far above the other.
TEST(CliSideSettings, ShadowEpsilonZeroOnTheLeftShowsAcneOnTheLeftOnly) {
  nlohmann::json j = compare_json("scenes/stress/shadow_acne.json",
                                  "--left raytrace --right raytrace --left-set shadow-epsilon=0 "
                                  "--right-set shadow-epsilon=1e-4");
  ASSERT_TRUE(j.contains("mismatch_classes")) << j.dump();
  const auto& wrong = j["mismatch_classes"]["shadow_wrong_side"];
  EXPECT_GE(wrong["left"].get<uint64_t>(), 1000u);
  EXPECT_EQ(wrong["right"].get<uint64_t>(), 0u);
  EXPECT_GE(j["mismatch_classes"]["shadow_acne"].get<uint64_t>(), 1000u);
  // Each side says where it differs from the shared options: shadow-epsilon selects the epsilon offset, as on
  // the command line, and 1e-4 is the shared epsilon already.
  EXPECT_EQ(j["left"]["settings"], nlohmann::json({"shadow-offset=epsilon", "shadow-epsilon=0"}));
  EXPECT_EQ(j["right"]["settings"], nlohmann::json({"shadow-offset=epsilon"}));
  // The same renderer with the same settings on both sides: nothing differs.
  nlohmann::json same = compare_json("scenes/stress/shadow_acne.json", "--left raytrace --right raytrace");
  EXPECT_EQ(same["diff"]["color"]["max"].get<double>(), 0.0);
}

TEST(CliSideSettings, TheRasterizersNormalOffsetAndBiasAtZeroShowItsAcne) {
  nlohmann::json j = compare_json("scenes/stress/shadow_acne.json",
                                  "--left raster --right raster --left-set shadow-bias=0 "
                                  "--left-set shadow-normal-offset=0");
  EXPECT_GE(j["mismatch_classes"]["shadow_wrong_side"]["left"].get<uint64_t>(), 1000u);  // measured 5 866
  EXPECT_LE(j["mismatch_classes"]["shadow_wrong_side"]["right"].get<uint64_t>(), 200u);  // the default's own
}

// Stages: the renderer's own, then "other" for what falls between them, so they add up to time_s; 5 % is the
// issue's bound (by construction they add up to it exactly, up to rounding).
TEST(CliSideSettings, EachSidesStagesAddUpToItsTime) {
  nlohmann::json j = compare_json("scenes/default.json", "--size 160x120");
  for (const char* side : {"left", "right"}) {
    const auto& run = j[side];
    double sum = 0;
    std::vector<std::string> names;
    for (const auto& s : run["stages"]) {
      EXPECT_GE(s["seconds"].get<double>(), 0.0);
      sum += s["seconds"].get<double>();
      names.push_back(s["name"].get<std::string>());
    }
    EXPECT_NEAR(sum, run["time_s"].get<double>(), 0.05 * run["time_s"].get<double>()) << side;
    ASSERT_GE(names.size(), 4u) << side;
    if (std::string(side) == "left") {  // raster
      EXPECT_EQ(names[3], "shadow maps");
    } else {  // raytrace
      EXPECT_EQ(names[1], "BVH build");
      EXPECT_EQ(names[2], "primary rays");
      EXPECT_EQ(names[3], "shadow rays");
    }
  }
}

TEST(CliSideSettings, BadSettingsAreBadInput) {
  auto dir = test::temp_dir();
  struct Case {
    std::string option, err;
  };
  for (const Case& c : {Case{"--left-set bogus=1", "rastray: --left-set bogus=1: expected KEY=VALUE with KEY one of "},
                        Case{"--left-set shadow-epsilon=-1",
                             "rastray: --left-set shadow-epsilon=-1: expected a finite number >= 0, got -1\n"},
                        Case{"--right-set precision=quad", "rastray: --right-set precision=quad: expected double or float\n"},
                        Case{"--right-set top-left=maybe",
                             "rastray: --right-set top-left=maybe: expected true or false, got maybe\n"},
                        Case{"--left-set =1", "rastray: --left-set =1: expected KEY=VALUE"}}) {
    auto r = test::run_cli("compare --size 16x12 --out " + q(dir / "out") + " " + c.option);
    EXPECT_EQ(r.exit_code, 2) << c.option;
    EXPECT_EQ(r.err.rfind(c.err, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.option;
  }
}

}  // namespace
}  // namespace rastray
