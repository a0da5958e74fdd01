// `rastray bench`'s raster primary pass row: timed beside our own primary rays, its ratio their quotient, and
// the two target lines it adds (raster primary / raytrace primary <= 0.5, raster frame / raytrace frame <= 1).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/test_support.h"

namespace rastray {
namespace {

nlohmann::json bench_json(const std::string& loops) {
  auto r = test::run_cli("bench --runs 1 --warmup 0 --no-naive --size 48x36 --json --loops " + loops);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out.substr(r.out.find('{'), r.out.rfind('}') - r.out.find('{') + 1));
}

const nlohmann::json* find(const nlohmann::json& list, const std::string& key, const std::string& value) {
  for (const nlohmann::json& x : list)
    if (x.value(key, "") == value) return &x;
  return nullptr;
}

TEST(BenchRasterPrimary, RowAndTargets) {
  nlohmann::json j = bench_json("primary,raster,raytrace,raster-primary");
  if (j.contains("scenes")) j = j["scenes"][0];
  const nlohmann::json* row = find(j["rows"], "loop", "raster-primary");
  ASSERT_NE(row, nullptr) << j.dump();
  const nlohmann::json* primary = find(j["rows"], "loop", "primary");
  ASSERT_NE(primary, nullptr);
  // The peer is the primary row's own time: the ratio is exactly ours / that.
  EXPECT_EQ((*row)["peer"]["median_s"], (*primary)["ours"]["median_s"]);
  EXPECT_DOUBLE_EQ((*row)["ratio"].get<double>(),
                   (*row)["ours"]["median_s"].get<double>() / (*primary)["ours"]["median_s"].get<double>());
  const nlohmann::json* pass = find(j["targets"], "what", "raster primary pass / raytrace primary");
  ASSERT_NE(pass, nullptr);
  EXPECT_EQ((*pass)["limit"], 0.5);
  const nlohmann::json* frame = find(j["targets"], "what", "raster frame / raytrace frame");
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ((*frame)["limit"], 1.0);
}

TEST(BenchRasterPrimary, TimesItsOwnPrimaryRaysAlone) {
  nlohmann::json j = bench_json("raster-primary");
  if (j.contains("scenes")) j = j["scenes"][0];
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_GT(j["rows"][0]["peer"]["median_s"].get<double>(), 0);
}

}  // namespace
}  // namespace rastray
