// rastray accuracy --roots: the torus root finders and the tessellation levels against the long-double
// reference, and the finders on the stiff tori. Release only: its 1024-segment tessellation and the stiff ray
// sets take minutes under AddressSanitizer, and the functions it calls are tested there on their own
// (tests/common/geometry/root_finders_test.cpp).
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

TEST(CliAccuracyRoots, FindersAndLevelsAgainstTheReference) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "Release only (see the file's comment)";
#endif
  auto dir = test::temp_dir();
  auto r = test::run_cli("accuracy " + q(test::asset("scenes/torus.json")) + " --roots --size 96x72 --out " +
                         q(dir) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out.substr(r.out.find('{'), r.out.rfind('}') - r.out.find('{') + 1));
  std::map<std::string, nlohmann::json> row;
  for (const auto& v : j["variants"]) row[v["label"].get<std::string>()] = v;
  // The default finder is the reference's starting point: no pixel's coverage differs, depth within 1e-13
  // (the reference polishes it by a few hundred ulps at most).
  ASSERT_TRUE(row.count("rt isolate"));
  EXPECT_EQ(row["rt isolate"]["silhouette_px"], 0);
  EXPECT_LT(row["rt isolate"]["depth_rel_max"].get<double>(), 1e-13);
  // Newton lands on far roots: a depth error of whole percent somewhere.
  EXPECT_GT(row["rt newton"]["depth_rel_max"].get<double>(), 1e-3);
  // The tessellation's errors fall with the level: each of the depth and silhouette errors at 1024 below 8's.
  EXPECT_LT(row["raster tess 1024"]["depth_rel_mean"].get<double>(),
            row["raster tess 8"]["depth_rel_mean"].get<double>() / 100);
  EXPECT_LT(row["raster tess 1024"]["silhouette_px"].get<int>(), row["raster tess 8"]["silhouette_px"].get<int>());
  // The stiff tori: the default misses nothing; closed form loses grazing pairs, newton takes far roots.
  std::map<std::string, nlohmann::json> stiff;
  for (const auto& s : j["stiff_tori"]) stiff[s["case"].get<std::string>() + " " + s["finder"].get<std::string>()] = s;
  for (const char* c : {"inner_equator", "thin", "far_1e5"}) {
    const auto& d = stiff[std::string(c) + " isolate"];
    EXPECT_EQ(d["missed"], 0) << c;
    EXPECT_EQ(d["false_hits"], 0) << c;
    EXPECT_EQ(d["wrong_root"], 0) << c;
  }
  EXPECT_GT(stiff["inner_equator closed-form"]["missed"].get<int>(), 0);
  EXPECT_GT(stiff["thin newton"]["wrong_root"].get<int>(), 0);
  for (const char* f : {"roots.json", "roots.csv"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) EXPECT_TRUE(std::filesystem::exists(dir / "roots.png"));
}

}  // namespace
}  // namespace rastray
