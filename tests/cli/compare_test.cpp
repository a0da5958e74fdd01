// rastray compare: the files it writes and the summary's fields.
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

TEST(CliCompare, WritesEveryFileAndTheSummaryFields) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare --size 160x120 --out \"" + dir.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"left.png", "right.png", "left_depth.pfm", "right_depth.pfm", "depth_diff.png",
                        "side_by_side.png", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  nlohmann::json s = read_json(dir / "summary.json");
  for (const char* k : {"scene", "width", "height", "triangles", "features", "skipped", "left", "right", "diff"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["width"], 160);
  EXPECT_EQ(s["height"], 120);
  for (const char* side : {"left", "right"})
    for (const char* k : {"renderer", "time_s", "covered", "counters"})
      EXPECT_TRUE(s[side].contains(k)) << side << "." << k;
  EXPECT_EQ(s["left"]["renderer"], "raster");
  EXPECT_EQ(s["right"]["renderer"], "raytrace");
  const nlohmann::json& d = s["diff"];
  for (const char* k : {"coverage_mismatch", "prim_mismatch", "depth_abs", "depth_rel", "color"})
    EXPECT_TRUE(d.contains(k)) << k;
  for (const char* k : {"mean", "rms", "max", "p99"}) EXPECT_TRUE(d["depth_abs"].contains(k)) << k;
  for (const char* k : {"mean", "max"}) EXPECT_TRUE(d["depth_rel"].contains(k)) << k;
  for (const char* k : {"max", "psnr"}) EXPECT_TRUE(d["color"].contains(k)) << k;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

// At 10^7 from the origin float vertices 1 apart collapse most of the scene's triangles: the console's scene
// line says how many were dropped, not only how many are left.
TEST(CliCompare, SceneLineCountsTrianglesDroppedAtLoad) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare \"" + test::asset("scenes/stress/offset_1e7.json").string() +
                         "\" --size 32x24 --out \"" + dir.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json s = read_json(dir / "summary.json");
  const int dropped = s["degenerate_skipped"].get<int>();
  ASSERT_GT(dropped, 0);
  const std::string expected = std::to_string(s["triangles"].get<int>()) + " triangles, " +
                               std::to_string(s["spheres"].get<int>()) + " spheres (" + std::to_string(dropped) +
                               " of " + std::to_string(s["triangles"].get<int>() + dropped) + " dropped as zero-area)";
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
}

TEST(CliCompare, JsonOnStdoutEqualsSummaryFile) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare --size 64x48 --left raster-naive --right raytrace-naive --json --out \"" +
                         dir.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json printed = nlohmann::json::parse(r.out);
  EXPECT_EQ(printed, read_json(dir / "summary.json"));
  // The naive loops are bit-identical, so their diff is empty.
  EXPECT_EQ(printed["diff"]["coverage_mismatch"], 0);
  EXPECT_EQ(printed["diff"]["prim_mismatch"], 0);
  EXPECT_EQ(printed["diff"]["color"]["max"], 0.0);
}

TEST(CliCompare, SkippedStagesListedForAPlainMesh) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare \"" + test::asset("meshes/cube.obj").string() + "\" --size 64x64 --json --out \"" +
                         dir.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json s = nlohmann::json::parse(r.out);
  std::string skipped = s["skipped"].dump();
  EXPECT_NE(skipped.find("spheres"), std::string::npos);
  EXPECT_EQ(s["triangles"], 12);
}

TEST(CliCompare, UnknownRendererIsBadInput) {
  auto r = test::run_cli("compare --left rasterizer --out \"" + test::temp_dir().string() + "\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown renderer 'rasterizer'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

// Debian's concave_polygon.obj (a ring drawn as one concave face): its triangles no longer overlap
// (tests/common/obj_faces_test.cpp), so no two of them tie in depth and both loops pick the same one at
// every pixel (tinyobjloader's overlapping triangles gave 2 161 primitive mismatches at 640x480).
TEST(CliCompare, ConcaveObjFaceHasNoOverlappingTriangles) {
  const std::string obj = "/usr/share/assimp/models/OBJ/concave_polygon.obj";
  if (!std::filesystem::exists(obj)) GTEST_SKIP() << obj << " not installed (assimp-testmodels)";
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare \"" + obj + "\" --json --out \"" + dir.string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["triangles"], 64);  // 66 corners - 2
  EXPECT_EQ(j["diff"]["prim_mismatch"], 0);
  EXPECT_EQ(j["mismatch_classes"]["depth_tie"], 0);
  EXPECT_TRUE(j["warnings"].empty());
}

}  // namespace
}  // namespace rastray
