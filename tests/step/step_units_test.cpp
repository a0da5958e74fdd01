// What one step of each unit is: an inner step one test, an outer step one triangle (all the pixels it
// tests) or one pixel (all its tests), a block one row or one tile; lockstep by work at the same cost.
#include <set>

#include "step_test_util.h"

namespace rastray {
namespace {

using step_test::make_cursor;

Scene shadowless_default() { return step_test::without_shadows(step_test::sized(default_scene(), 64, 48)); }

TEST(StepUnits, NaiveRasterOuterIsEveryPixelOnce) {
  Scene scene = shadowless_default();
  auto c = make_cursor("raster-naive", scene, RenderOptions{});
  const uint64_t pixels = 64 * 48;
  for (int prim = 0; prim < 3; ++prim) {
    std::set<std::pair<int, int>> seen;
    for (uint64_t i = 0; i < pixels; ++i) {
      uint64_t work = c->work();
      c->advance(StepUnit::Inner);
      EXPECT_EQ(c->work(), work + 1);  // one test a step
      CursorPosition p = c->position();
      EXPECT_EQ(p.prim, uint32_t(prim));
      seen.insert({p.x, p.y});
    }
    EXPECT_EQ(seen.size(), pixels);
    EXPECT_EQ(c->position().outer, uint64_t(prim + 1));
    EXPECT_EQ(c->position().inner, 0u);
  }
}

TEST(StepUnits, FastRasterOuterIsItsBoundingBox) {
  Scene scene = shadowless_default();
  auto c = make_cursor("raster", scene, RenderOptions{});
  for (int t = 0; t < 40; ++t) {
    // From a triangle's start (an inner step over a triangle with nothing on screen lands inside the next).
    if (c->position().inner != 0) c->advance(StepUnit::Outer);
    uint64_t outer = c->position().outer, steps = 0, total = 0;
    Counters before = c->frame().counters;
    while (c->position().outer == outer) {
      c->advance(StepUnit::Inner);
      CursorPosition p = c->position();
      if (steps++ == 0) total = p.inner_total;
      if (p.outer != outer) break;
      // Every pixel it tests is in its box, and the box's count is what it tests.
      EXPECT_GE(p.x, p.box_x0);
      EXPECT_LE(p.x, p.box_x1);
      EXPECT_GE(p.y, p.box_y0);
      EXPECT_LE(p.y, p.box_y1);
      EXPECT_EQ(p.inner, steps);
    }
    const Counters& after = c->frame().counters;
    EXPECT_EQ(after.intersection_tests - before.intersection_tests, steps);
    if (after.triangles_culled == before.triangles_culled) {
      EXPECT_EQ(steps, total);
    }
  }
}

// The last test's outcome agrees with the counters it moved.
TEST(StepUnits, LastTestMatchesCounters) {
  Scene scene = shadowless_default();
  for (std::string loop : {"raster", "raster-naive"}) {
    auto c = make_cursor(loop, scene, RenderOptions{});
    // The floor's first triangle: most of its tests pass.
    uint64_t passes = 0;
    for (int i = 0; i < 4000; ++i) {
      Counters before = c->frame().counters;
      c->advance(StepUnit::Inner);
      const LastTest& t = c->last_test();
      const Counters& after = c->frame().counters;
      ASSERT_TRUE(t.performed);
      bool passed = t.covered && t.depth_passed.value_or(false);
      EXPECT_EQ(after.depth_tests_passed - before.depth_tests_passed, passed ? 1u : 0u) << loop;
      EXPECT_EQ(t.covered, t.depth_passed.has_value()) << loop;
      passes += passed;
    }
    EXPECT_GT(passes, 0u) << loop;
  }
}

TEST(StepUnits, NaiveRaytraceOuterIsEveryPrimitiveOnce) {
  Scene scene = shadowless_default();
  auto c = make_cursor("raytrace-naive", scene, RenderOptions{});
  c->advance(StepUnit::Outer, 64 * 20 + 30);  // a pixel that sees the floor
  const uint64_t prims = scene.primitive_count();
  for (uint64_t i = 0; i < prims; ++i) {
    uint64_t work = c->work();
    c->advance(StepUnit::Inner);
    EXPECT_EQ(c->work(), work + 1);
    if (i + 1 < prims) {
      EXPECT_EQ(c->position().prim, uint32_t(i));
    }
  }
  EXPECT_EQ(c->position().outer, uint64_t(64 * 20 + 31));
}

TEST(StepUnits, FastRaytraceInnerIsOneNode) {
  Scene scene = shadowless_default();
  auto c = make_cursor("raytrace", scene, RenderOptions{});
  c->advance(StepUnit::Outer, 64 * 24 + 20);
  uint64_t nodes = 0;
  while (c->position().outer == uint64_t(64 * 24 + 20)) {
    Counters before = c->frame().counters;
    c->advance(StepUnit::Inner);
    EXPECT_TRUE(c->last_test().performed);
    if (c->position().outer == uint64_t(64 * 24 + 20)) {
      EXPECT_EQ(c->frame().counters.bvh_nodes_visited, before.bvh_nodes_visited + 1);
      EXPECT_GE(c->position().node, 0);
    }
    ++nodes;
  }
  EXPECT_GT(nodes, 2u);
}

TEST(StepUnits, BlocksAreRowsAndTiles) {
  Scene scene = shadowless_default();
  for (std::string loop : {"raytrace", "raytrace-naive"}) {
    auto c = make_cursor(loop, scene, RenderOptions{});
    c->advance(StepUnit::Inner, 3);  // part-way into pixel 0: the block finishes the row
    c->advance(StepUnit::Block);
    EXPECT_EQ(c->position().outer, 64u) << loop;
    c->advance(StepUnit::Block, 2);
    EXPECT_EQ(c->position().outer, 3u * 64) << loop;
  }
  auto naive = make_cursor("raster-naive", scene, RenderOptions{});
  naive->advance(StepUnit::Block);
  EXPECT_EQ(naive->position().inner, 64u);
  // The fast rasterizer's block: the current triangle's pixels in one 32x32 tile.
  auto fast = make_cursor("raster", scene, RenderOptions{});
  fast->advance(StepUnit::Outer);  // the floor's first triangle spans several tiles
  for (int b = 0; b < 20; ++b) {
    std::set<std::pair<int, int>> tiles;
    uint64_t outer = fast->position().outer;
    fast->advance(StepUnit::Inner);
    tiles.insert({fast->position().x / 32, fast->position().y / 32});
    uint64_t inner = fast->position().inner;
    fast->advance(StepUnit::Block);
    if (fast->position().outer != outer || fast->position().inner == 0) continue;
    tiles.insert({fast->position().x / 32, fast->position().y / 32});
    EXPECT_EQ(tiles.size(), 1u);
    EXPECT_GE(fast->position().inner, inner);
  }
}

// Two loops advanced to the same work have done the same number of tests, give or take one step.
TEST(StepUnits, LockstepByWork) {
  Scene scene = shadowless_default();
  for (uint64_t work : {uint64_t(1), uint64_t(777), uint64_t(20000)}) {
    for (const std::string& loop : step_test::kLoops) {
      auto c = make_cursor(loop, scene, RenderOptions{});
      c->advance_to_work(work);
      if (c->position().phase != CursorPhase::Loop) continue;  // a loop done sooner stops there
      EXPECT_GE(c->work(), work) << loop;
      // Raster and naive raycaster steps cost one test; a BVH node at most one box and a leaf's primitives.
      EXPECT_LE(c->work(), work + (loop == "raytrace" ? 17 : 0)) << loop;
    }
  }
}

}  // namespace
}  // namespace rastray
