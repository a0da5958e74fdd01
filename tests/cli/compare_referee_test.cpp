// compare's referee in summary.json: diff.referee counts every disputed pixel by verdict, each class says
// whom it favours, and on the asset scenes the raycaster (the right side) is never the wrong one -- every
// disagreement there is the rasterizer's tessellation or its shadow map. A shadow-ray start that lets a
// quad's other half shadow it (acne along the Cornell box's seams) fails this.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

nlohmann::json compare_json(const std::string& args) {
  auto r = test::run_cli("compare " + args + " --json --out " + q(test::temp_dir()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(CliCompareReferee, TheRaycasterIsRightOnTheAssetScenes) {
  for (const char* scene : {"default.json", "cornell_box.json", "textured_cube.json"}) {
    nlohmann::json j = compare_json(q(test::asset(std::string("scenes/") + scene)) + " --size 320x240");
    const nlohmann::json& v = j["diff"]["referee"];
    ASSERT_TRUE(v.is_object()) << scene;
    EXPECT_EQ(v["left_right"], 0) << scene;
    EXPECT_EQ(v["both_wrong"], 0) << scene;
    EXPECT_GT(v["right_right"].get<int>(), 0) << scene;
    // Every primitive or shadow disagreement has a verdict; the classes' verdicts add up to the same counts.
    uint64_t by_class = 0;
    for (const auto& [name, f] : j["mismatch_classes"]["favours"].items())
      for (const char* k : {"left_right", "right_right", "both_wrong", "tie"}) by_class += f[k].get<uint64_t>();
    uint64_t total = 0;
    for (const char* k : {"left_right", "right_right", "both_wrong", "tie"}) total += v[k].get<uint64_t>();
    EXPECT_EQ(by_class, total) << scene;
    EXPECT_GE(total, j["diff"]["prim_mismatch"].get<uint64_t>()) << scene;
  }
}

// With the rounding variants the referee finds the rasterizer wrong, and says where the answer is a tie.
TEST(CliCompareReferee, RoundingVariantsAreFoundWrongTiesAreTies) {
  nlohmann::json f = compare_json(q(test::asset("scenes/stress/pixel_centre_grid.json")) + " --edge-functions float");
  EXPECT_GT(f["diff"]["referee"]["right_right"].get<int>(), 100);
  EXPECT_EQ(f["diff"]["referee"]["left_right"], 0);
  EXPECT_GT(f["mismatch_classes"]["favours"]["edge_rounding"]["right_right"].get<int>(), 100);
  nlohmann::json t = compare_json(q(test::asset("scenes/stress/pixel_centre_grid.json")) + " --no-top-left");
  EXPECT_GT(t["diff"]["referee"]["tie"].get<int>(), 0);
  EXPECT_EQ(t["mismatch_classes"]["favours"]["fill_rule_edge"]["tie"], t["mismatch_classes"]["fill_rule_edge"]);
}

}  // namespace
}  // namespace rastray
