// The raycasters' cost maps (RenderOptions::cost_map): per pixel, the primary ray's primitive tests and node
// visits and its shadow rays', apart. They are the frame's counters split by pixel, so they must sum to them
// exactly, on every rung of the ladder; and on the `none` rung every primary ray tests every primitive.
#include <gtest/gtest.h>

#include <numeric>

#include "raytrace/raytrace.h"
#include "support/scenes.h"

namespace rastray {
namespace {

uint64_t sum(const CountPerPixel& v) { return std::accumulate(v.begin(), v.end(), uint64_t(0)); }

void expect_sums_to_counters(const FrameBuffer& f, const std::string& what) {
  const CostMap& c = f.cost;
  ASSERT_EQ(c.of(CostKind::PrimaryTests).size(), size_t(f.width) * f.height) << what;
  EXPECT_EQ(sum(c.of(CostKind::PrimaryTests)) + sum(c.of(CostKind::ShadowTests)), f.counters.intersection_tests)
      << what;
  EXPECT_EQ(sum(c.of(CostKind::PrimaryNodes)) + sum(c.of(CostKind::ShadowNodes)), f.counters.bvh_nodes_visited)
      << what;
  EXPECT_GT(sum(c.of(CostKind::ShadowTests)), 0u) << what << ": the default scene casts shadows";
  EXPECT_TRUE(c.of(CostKind::EdgeTests).empty()) << what << ": a raycaster tests no edges";
}

TEST(RayCost, MapsSumToTheCountersOnEveryRung) {
  Scene scene = test::asset_scene("default", 40, 30);
  RenderOptions o;
  o.threads = 2;
  o.cost_map = true;
  expect_sums_to_counters(raytrace::render_naive(scene, o), "raytrace-naive");
  for (const auto& [accel, name] : kAccelNames) {
    o.accel = accel;
    expect_sums_to_counters(raytrace::render_fast(scene, o), std::string("--accel ") + std::string(name));
  }
}

TEST(RayCost, NoneRungTestsEveryPrimitiveAtEveryPixel) {
  Scene scene = test::asset_scene("default", 32, 24);
  RenderOptions o;
  o.threads = 2;
  o.cost_map = true;
  o.accel = AccelStructure::None;
  FrameBuffer f = raytrace::render_fast(scene, o);
  const auto& primary = f.cost.of(CostKind::PrimaryTests);
  for (size_t i = 0; i < primary.size(); ++i) ASSERT_EQ(primary[i], scene.primitive_count()) << "pixel " << i;
  EXPECT_EQ(sum(primary), uint64_t(scene.primitive_count()) * 32 * 24);
  EXPECT_EQ(sum(f.cost.of(CostKind::PrimaryNodes)), 0u);
}

TEST(RayCost, BvhSpendsLessThanEveryPrimitive) {
  Scene scene = test::asset_scene("default", 32, 24);
  RenderOptions o;
  o.threads = 2;
  o.cost_map = true;
  o.accel = AccelStructure::None;
  const uint64_t none = sum(raytrace::render_fast(scene, o).cost.of(CostKind::PrimaryTests));
  o.accel = AccelStructure::Bvh;
  const uint64_t bvh = sum(raytrace::render_fast(scene, o).cost.of(CostKind::PrimaryTests));
  EXPECT_LT(bvh * 20, none) << "the BVH tests at least 20 times fewer primitives than every primitive";
}

TEST(RayCost, NothingAllocatedUnlessAsked) {
  Scene scene = test::asset_scene("default", 16, 12);
  RenderOptions o;
  o.threads = 1;
  EXPECT_FALSE(raytrace::render_fast(scene, o).cost.recorded());
}

}  // namespace
}  // namespace rastray
