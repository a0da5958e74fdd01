// The ladders and the cost maps on the command line: --accel and --raster-traversal reach the renderers (same
// image, other counters), bad names are refused, render --cost writes a picture, and compare writes both sides'
// cost maps with summary.json's left.cost / right.cost, whose totals are the counters' own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>

#include "common/image/png_file.h"
#include "support/test_support.h"

namespace rastray {
namespace {

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }
const std::string kScene = "scenes/default.json";

std::string read_file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

nlohmann::json render_json(const std::string& options, const std::filesystem::path& png) {
  auto r = test::run_cli("render " + q(test::asset(kScene)) + " --size 48x36 --json --out " + q(png) + " " + options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(CliLadders, AccelChangesTheWorkNotThePicture) {
  auto dir = test::temp_dir();
  nlohmann::json bvh = render_json("--renderer raytrace", dir / "bvh.png");
  nlohmann::json grid = render_json("--renderer raytrace --accel grid", dir / "grid.png");
  nlohmann::json none = render_json("--renderer raytrace --accel none", dir / "none.png");
  EXPECT_EQ(read_file_bytes(dir / "bvh.png"), read_file_bytes(dir / "grid.png"));
  EXPECT_EQ(read_file_bytes(dir / "bvh.png"), read_file_bytes(dir / "none.png"));
  EXPECT_NE(bvh["counters"]["intersection_tests"], grid["counters"]["intersection_tests"]);
  EXPECT_GT(none["counters"]["intersection_tests"].get<uint64_t>(), 10 * bvh["counters"]["intersection_tests"].get<uint64_t>());
}

TEST(CliLadders, RasterTraversalChangesTheWorkNotThePicture) {
  auto dir = test::temp_dir();
  nlohmann::json tiles = render_json("--renderer raster", dir / "tiles.png");
  nlohmann::json bbox = render_json("--renderer raster --raster-traversal bbox", dir / "bbox.png");
  EXPECT_EQ(read_file_bytes(dir / "tiles.png"), read_file_bytes(dir / "bbox.png"));
  EXPECT_NE(tiles["counters"]["intersection_tests"], bbox["counters"]["intersection_tests"]);
  EXPECT_LT(bbox["counters"]["block_tests"].get<uint64_t>(), tiles["counters"]["block_tests"].get<uint64_t>())
      << "bbox rules out no tiles in the camera pass";
}

TEST(CliLadders, BadNamesAreBadInput) {
  auto dir = test::temp_dir();
  auto a = test::run_cli("render " + q(test::asset(kScene)) + " --size 16x12 --accel octree --out " + q(dir / "a.png"));
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_EQ(a.err, "rastray: --accel octree: expected one of none, sphere, box, grid, kdtree, bvh-median, bvh\n");
  auto t = test::run_cli("render " + q(test::asset(kScene)) + " --size 16x12 --raster-traversal zigzag --out " +
                         q(dir / "t.png"));
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_EQ(t.err, "rastray: --raster-traversal zigzag: expected one of screen, bbox, tiles, hierarchical\n");
  auto c = test::run_cli("render " + q(test::asset(kScene)) + " --size 16x12 --cost c.jpg --out " + q(dir / "c.png"));
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_EQ(c.err, "rastray: --cost c.jpg: expected a .png file name\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png") || std::filesystem::exists(dir / "t.png") ||
               std::filesystem::exists(dir / "c.png"));
}

TEST(CliLadders, RenderCostWritesAPictureAndItsFigures) {
  auto dir = test::temp_dir();
  nlohmann::json j = render_json("--renderer raytrace --cost " + q(dir / "cost.png"), dir / "r.png");
  ImageRGBA8 cost = read_png(dir / "cost.png");
  EXPECT_GT(cost.width, 48) << "the map and its colour bar";
  EXPECT_EQ(j["cost"]["primary_tests"]["total"].get<uint64_t>() + j["cost"]["shadow_tests"]["total"].get<uint64_t>(),
            j["counters"]["intersection_tests"].get<uint64_t>());
}

TEST(CliLadders, CompareWritesBothCostMapsSummingToTheCounters) {
  auto dir = test::temp_dir();
  auto r = test::run_cli("compare --size 48x36 --json --out " + q(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json s = nlohmann::json::parse(r.out);
  EXPECT_TRUE(std::filesystem::exists(dir / "left_cost.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "right_cost.png"));
  const nlohmann::json& left = s["left"], &right = s["right"];  // raster, raytrace
  EXPECT_EQ(left["cost"]["edge_tests"]["total"].get<uint64_t>() +
                left["cost"]["elsewhere"]["intersection_tests"].get<uint64_t>(),
            left["counters"]["intersection_tests"].get<uint64_t>());
  EXPECT_EQ(right["cost"]["primary_tests"]["total"].get<uint64_t>() +
                right["cost"]["shadow_tests"]["total"].get<uint64_t>(),
            right["counters"]["intersection_tests"].get<uint64_t>());
  EXPECT_LE(right["cost"]["primary_tests"]["p99"].get<uint64_t>(), right["cost"]["primary_tests"]["max"].get<uint64_t>());
}

}  // namespace
}  // namespace rastray
