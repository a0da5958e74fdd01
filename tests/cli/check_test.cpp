// rastray check on a clean closed mesh and on one with a known self-intersection.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

TEST(CliCheck, CleanCubeExitsZero) {
  auto r = test::run_cli("check \"" + test::asset("meshes/cube.obj").string() + "\" --size 64x64 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["clean"].get<bool>());
  EXPECT_TRUE(j["self_intersections"].empty());
  EXPECT_TRUE(j["degenerate"].empty());
  EXPECT_TRUE(j["non_manifold_edges"].empty());
}

TEST(CliCheck, KnownSelfIntersectionIsFoundWithItsPixels) {
  // Two triangles crossing through each other (faces 1 and 2 of the file), seen from the front.
  auto dir = test::temp_dir();
  std::ofstream(dir / "cross.obj") << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nv 0 -1 -1\nv 0 -1 1\nv 0 1 0.2\n"
                                      "f 1 2 3\nf 4 5 6\n";
  auto r = test::run_cli("check \"" + (dir / "cross.obj").string() + "\" --size 64x64 --json");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["self_intersections"].size(), 1u);
  EXPECT_EQ(j["self_intersections"][0], nlohmann::json::array({0, 1}));
  EXPECT_GT(j["pixels"]["on_self_intersections"].get<int>(), 0);
}

}  // namespace
}  // namespace rastray
