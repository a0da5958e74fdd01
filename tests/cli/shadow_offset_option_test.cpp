// --shadow-offset on the command line: the error-bound offset by default, the epsilon when asked for (or when
// an epsilon option is given), a bad value refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

// Of compare's shadow pixels on the scene moved to 1e5, how many the raycaster (the right side) got wrong.
uint64_t raycaster_wrong(const std::string& options) {
  auto r = test::run_cli("compare " + q(test::asset("scenes/stress/shadow_offset_1e5.json")) + " --json --out " +
                         q(test::temp_dir()) + " " + options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["mismatch_classes"]["shadow_wrong_side"]["right"].get<uint64_t>();
}

// At 1e5 the scaled epsilon is 10 world units, past the light: every shadow ray skips its occluder
// (measured: 1 490 pixels wrong). The error bound is ~1e-10 there: measured 0 wrong.
TEST(CliShadowOffset, DefaultIsTheBoundEpsilonOnRequest) {
  EXPECT_LE(raycaster_wrong(""), 10u);
  EXPECT_LE(raycaster_wrong("--shadow-epsilon 1e-4 --shadow-offset bound"), 10u);  // the explicit choice wins
  EXPECT_GE(raycaster_wrong("--shadow-offset epsilon"), 1000u);
  EXPECT_GE(raycaster_wrong("--shadow-epsilon 1e-4"), 1000u);  // an epsilon option selects the epsilon
}

TEST(CliShadowOffset, UnknownValueIsBadInput) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("render " + q(test::asset("scenes/default.json")) +
                         " --renderer raytrace --size 16x12 --shadow-offset ulps --out " + q(dir / "r.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rastray: --shadow-offset ulps: expected bound or epsilon\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "r.png"));
}

}  // namespace
}  // namespace rastray
