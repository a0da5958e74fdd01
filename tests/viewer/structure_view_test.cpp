// The structure overlay's walk (viewer/structure_view.h) against the structures' own traversals: on every
// pixel of the default scene it is the lower bound its header says it is -- no more primitives than the
// real query tests (on the rungs that list each primitive once), no more cells than the kd-tree's query
// visits -- and when the ray hits, it enters a leaf (cell, object) with primitives in it.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/scene/load/scene_loader.h"
#include "common/shading/primitive_hit.h"
#include "raytrace/accel/accelerator.h"
#include "raytrace/bvh.h"
#include "support/test_support.h"
#include "viewer/structure_view.h"

namespace rastray {
namespace {

class StructureWalk : public ::testing::TestWithParam<AccelStructure> {};

TEST_P(StructureWalk, IsALowerBoundOfTheRealQueryAndReachesTheHit) {
  auto scene = std::make_shared<Scene>(load_scene(test::asset("scenes/default.json")));
  resize_camera(*scene, 64, 48);
  viewer::StructureView view;
  view.update(scene, GetParam(), 1);
  ASSERT_TRUE(view.built());
  EXPECT_FALSE(view.shapes(3).empty());
  auto accel = raytrace::make_accelerator(*scene, GetParam(), 1);
  const CameraFrame cam(scene->camera);
  const geometry::RayTriangleTest test{};
  std::unique_ptr<raytrace::Bvh> scalar;
  if (GetParam() == AccelStructure::Bvh || GetParam() == AccelStructure::BvhMedian)
    scalar = std::make_unique<raytrace::Bvh>(
        *scene, 1, raytrace::Bvh::Traversal::Scalar,
        GetParam() == AccelStructure::Bvh ? raytrace::BvhSplit::Sah : raytrace::BvhSplit::Median);
  int hits = 0;
  const bool listed_repeatedly = GetParam() == AccelStructure::Grid || GetParam() == AccelStructure::KdTree;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      PrimaryRay r = primary_ray(cam, x, y);
      Counters k;
      std::optional<PrimitiveHit> hit = accel->closest(r.ray, r.t_min, r.t_max, test, k);
      viewer::RayWalk w = view.walk(r.ray, r.t_min, hit ? hit->t : r.t_max);
      // The grid and the kd-tree list a primitive in every cell it overlaps and their queries test it once
      // (recent_prims.h), so there the walk's count of listings may exceed the tests.
      if (!listed_repeatedly) EXPECT_LE(w.primitives, k.intersection_tests) << "pixel " << x << ", " << y;
      // The kd-tree's query is the same walk, near cell first, stopping at the hit: it visits no fewer cells.
      if (GetParam() == AccelStructure::KdTree)
        EXPECT_LE(w.entered.size(), k.bvh_nodes_visited) << "pixel " << x << ", " << y;
      // So is the BVH's teaching path (the fast path counts 8-wide nodes, fewer than the binary boxes).
      if (scalar) {
        Counters ks;
        scalar->closest_scalar(r.ray, r.t_min, r.t_max, test, ks);
        EXPECT_LE(w.entered.size(), ks.bvh_nodes_visited) << "pixel " << x << ", " << y;
      }
      if (hit) {
        ++hits;
        EXPECT_FALSE(w.entered.empty()) << "pixel " << x << ", " << y;
        EXPECT_GE(w.primitives, 1u) << "pixel " << x << ", " << y << ": no entered leaf lists the hit";
      }
    }
  EXPECT_GT(hits, 64 * 48 / 2);
}

INSTANTIATE_TEST_SUITE_P(Rungs, StructureWalk,
                         ::testing::Values(AccelStructure::Sphere, AccelStructure::Box, AccelStructure::Grid,
                                           AccelStructure::KdTree, AccelStructure::BvhMedian, AccelStructure::Bvh),
                         [](const auto& info) {
                           std::string n(name_of(info.param, kAccelNames));
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(ViewerCli, AnUnknownShowModeOrStructureDepthIsBadInput) {
  const std::pair<const char*, const char*> cases[] = {
      {"view --show-left costs --screenshot /tmp/never.png", "--show-left: expected colour, depth, ids or cost"},
      {"view --structure 13 --screenshot /tmp/never.png", "--structure: expected an integer from 0 to 12"}};
  for (const auto& [args, message] : cases) {
    auto r = test::run_cli(args);
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("rastray: ", 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace rastray
