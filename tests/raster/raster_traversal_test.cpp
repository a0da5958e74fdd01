// The fast rasterizer's traversals (screen, bbox, tiles, hierarchical) visit different pixels with the same
// pixel body: every one must give the screen traversal's frame bit for bit. And the cost maps: per pixel what
// the counters count, so that the maps plus `elsewhere` are the counters exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/shading/drawn_triangles.h"
#include "raster/raster.h"
#include "raster/zbuffer.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray::raster {
namespace {

constexpr int kWidth = 96, kHeight = 72;
constexpr RasterTraversal kTraversals[] = {RasterTraversal::Screen, RasterTraversal::BBox, RasterTraversal::Tiles,
                                           RasterTraversal::Hierarchical};

std::vector<std::string> stress_scene_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(test::asset("scenes/stress")))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem());
  std::sort(names.begin(), names.end());
  return names;
}

// Every asset scene and every stress scene at kWidth x kHeight, named.
std::vector<std::pair<std::string, Scene>> all_scenes() {
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const std::string& name : test::asset_scene_names())
    scenes.emplace_back(name, test::asset_scene(name, kWidth, kHeight));
  for (const std::string& name : stress_scene_names())
    scenes.emplace_back("stress/" + name, test::stress_scene(name, kWidth, kHeight));
  return scenes;
}

// The default rules and variants that change the pixel body (and so the walk: only the default body rejects).
struct Variant {
  const char* name;
  EdgeFunctions edges;
  bool top_left;
  bool perspective;
  DepthFormat depth;
};
constexpr Variant kVariants[] = {
    {"default", EdgeFunctions::Double, true, true, DepthFormat::EyeDouble},
    {"no-top-left", EdgeFunctions::Double, false, true, DepthFormat::EyeDouble},
    {"float+float-depth", EdgeFunctions::Float, true, true, DepthFormat::Float},
    {"fixed4+reversed", EdgeFunctions::Fixed4, true, true, DepthFormat::ReversedFloat},
    {"fixed8+int24+no-top-left", EdgeFunctions::Fixed8, false, true, DepthFormat::Int24},
    {"affine", EdgeFunctions::Double, true, false, DepthFormat::EyeDouble},
};

RenderOptions options_for(const Variant& v, RasterTraversal traversal, bool cost_map = false) {
  RenderOptions o;
  o.threads = 2;
  o.edge_functions = v.edges;
  o.top_left_rule = v.top_left;
  o.perspective_correct = v.perspective;
  o.depth_format = v.depth;
  o.raster_traversal = traversal;
  o.cost_map = cost_map;
  return o;
}

std::string traversal_name(RasterTraversal t) { return std::string(name_of(t, kRasterTraversalNames)); }

uint64_t sum(const CountPerPixel& v) { return std::accumulate(v.begin(), v.end(), uint64_t(0)); }

TEST(RasterTraversal, EveryTraversalGivesTheScreenFrameBitForBit) {
  for (const auto& [name, scene] : all_scenes()) {
    for (const Variant& v : kVariants) {
      const FrameBuffer screen = render_fast(scene, options_for(v, RasterTraversal::Screen));
      for (RasterTraversal t : kTraversals) {
        if (t == RasterTraversal::Screen) continue;
        SCOPED_TRACE(name + ", " + v.name + ", " + traversal_name(t));
        const FrameBuffer f = render_fast(scene, options_for(v, t));
        EXPECT_TRUE(test::frames_identical(f, screen));
        // The same pixels covered, in the same order: the same depth tests, the same lookups.
        EXPECT_EQ(f.counters.depth_tests_passed, screen.counters.depth_tests_passed);
        EXPECT_EQ(f.counters.depth_tests_failed, screen.counters.depth_tests_failed);
        EXPECT_EQ(f.counters.shadow_rays, screen.counters.shadow_rays);
        EXPECT_EQ(f.counters.triangles_setup, screen.counters.triangles_setup);
      }
    }
  }
}

// The camera pass's screen triangles, set up as render_fast sets them up.
std::vector<ScreenTriangle> camera_screen_triangles(const Scene& scene, const RenderOptions& options) {
  const CameraFrame cam(scene.camera);
  const ScreenTriangles s = setup_triangles(raster_triangles(scene, cam, options), cam, 1, pixel_rules(options));
  std::vector<ScreenTriangle> out;
  for (size_t i = 0; i < s.triangles.size(); ++i)
    out.insert(out.end(), s.triangles[i].begin(), s.triangles[i].begin() + s.made[i]);
  return out;
}

// The maps sum, field by field with `elsewhere`, to the counters; and the cost map changes nothing else.
void expect_fast_maps_sum_to_counters(const Scene& scene, const RenderOptions& options) {
  RenderOptions plain = options;
  plain.cost_map = false;
  const FrameBuffer without = render_fast(scene, plain);
  EXPECT_FALSE(without.cost.recorded());
  const FrameBuffer f = render_fast(scene, options);
  EXPECT_TRUE(test::frames_identical(f, without));
  const Counters &k = f.counters, &e = f.cost.elsewhere;
  EXPECT_EQ(std::memcmp(&k, &without.counters, sizeof k), 0) << "the cost map changed the counters";
  const auto& edge = f.cost.of(CostKind::EdgeTests);
  const auto& depth = f.cost.of(CostKind::DepthTests);
  ASSERT_EQ(edge.size(), size_t(f.width) * f.height);
  ASSERT_EQ(depth.size(), edge.size());
  for (CostKind other : {CostKind::PrimaryTests, CostKind::PrimaryNodes, CostKind::ShadowTests, CostKind::ShadowNodes})
    EXPECT_TRUE(f.cost.of(other).empty());
  EXPECT_EQ(sum(edge) + e.intersection_tests, k.intersection_tests);
  EXPECT_EQ(sum(depth) + e.depth_tests_passed + e.depth_tests_failed, k.depth_tests_passed + k.depth_tests_failed);
  EXPECT_EQ(e.shadow_rays, k.shadow_rays);
  EXPECT_EQ(e.bvh_nodes_visited, k.bvh_nodes_visited);
  EXPECT_EQ(e.triangles_setup, k.triangles_setup);
  EXPECT_EQ(e.triangles_culled, k.triangles_culled);
  EXPECT_EQ(e.block_tests, k.block_tests);
  // A depth test only where the coverage test was run, and at most one per test.
  for (size_t i = 0; i < edge.size(); ++i) ASSERT_LE(depth[i], edge[i]) << "pixel " << i;
}

TEST(RasterTraversal, CostMapsSumToTheCounters) {
  for (const std::string name : {"default", "cornell_box"}) {
    const Scene scene = test::asset_scene(name, kWidth, kHeight);
    for (RasterTraversal t : kTraversals)
      for (const Variant& v : {kVariants[0], kVariants[4]}) {
        SCOPED_TRACE(name + ", " + v.name + ", " + traversal_name(t));
        expect_fast_maps_sum_to_counters(scene, options_for(v, t, true));
      }
  }
}

// Every traversal covers the same pixels in the same order: the depth-test maps are the screen traversal's.
TEST(RasterTraversal, DepthTestMapsAgree) {
  const Scene scene = test::asset_scene("default", kWidth, kHeight);
  const FrameBuffer screen = render_fast(scene, options_for(kVariants[0], RasterTraversal::Screen, true));
  for (RasterTraversal t : kTraversals) {
    SCOPED_TRACE(traversal_name(t));
    const FrameBuffer f = render_fast(scene, options_for(kVariants[0], t, true));
    EXPECT_EQ(f.cost.of(CostKind::DepthTests), screen.cost.of(CostKind::DepthTests));
  }
}

// screen: every pixel tests every screen triangle once, exactly.
TEST(RasterTraversal, ScreenTestsEveryTriangleAtEveryPixel) {
  const Scene scene = test::asset_scene("default", kWidth, kHeight);
  const RenderOptions o = options_for(kVariants[0], RasterTraversal::Screen, true);
  const size_t drawn = camera_screen_triangles(scene, o).size();
  ASSERT_GT(drawn, 100u);
  const FrameBuffer f = render_fast(scene, o);
  const auto& edge = f.cost.of(CostKind::EdgeTests);
  for (size_t i = 0; i < edge.size(); ++i) ASSERT_EQ(edge[i], drawn) << "pixel " << i;
}

// bbox: a pixel tests exactly the screen triangles whose (clipped) box holds it; in total, the boxes' areas.
// tiles and hierarchical test a subset of those.
TEST(RasterTraversal, BoxTestsTheTrianglesWhoseBoxHoldsThePixel) {
  for (const std::string name : {"default", "cornell_box", "textured_cube"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::asset_scene(name, kWidth, kHeight);
    const RenderOptions o = options_for(kVariants[0], RasterTraversal::BBox, true);
    CountPerPixel expected(size_t(kWidth) * kHeight, 0);
    uint64_t area = 0;
    for (const ScreenTriangle& t : camera_screen_triangles(scene, o)) {
      area += uint64_t(t.x1 - t.x0 + 1) * uint64_t(t.y1 - t.y0 + 1);
      for (int y = t.y0; y <= t.y1; ++y)
        for (int x = t.x0; x <= t.x1; ++x) ++expected[size_t(y) * kWidth + x];
    }
    const FrameBuffer box = render_fast(scene, o);
    EXPECT_EQ(sum(box.cost.of(CostKind::EdgeTests)), area);
    EXPECT_EQ(box.cost.of(CostKind::EdgeTests), expected);
    for (RasterTraversal t : {RasterTraversal::Tiles, RasterTraversal::Hierarchical}) {
      const FrameBuffer f = render_fast(scene, options_for(kVariants[0], t, true));
      const auto& edge = f.cost.of(CostKind::EdgeTests);
      for (size_t i = 0; i < edge.size(); ++i) ASSERT_LE(edge[i], expected[i]) << traversal_name(t) << " pixel " << i;
      EXPECT_GT(f.counters.block_tests, 0u);
    }
  }
}

// raster-naive: every pixel tests every primitive; its shadow rays' tests at their pixels; the rest elsewhere.
TEST(RasterTraversal, NaiveCostMapsSumToTheCounters) {
  for (const std::string name : {"default", "cornell_box"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::asset_scene(name, 32, 24);
    RenderOptions o;
    o.threads = 2;
    const FrameBuffer without = render_naive(scene, o);
    o.cost_map = true;
    const FrameBuffer f = render_naive(scene, o);
    EXPECT_TRUE(test::frames_identical(f, without));
    EXPECT_EQ(std::memcmp(&f.counters, &without.counters, sizeof f.counters), 0);
    const auto& primary = f.cost.of(CostKind::PrimaryTests);
    const auto& shadow = f.cost.of(CostKind::ShadowTests);
    ASSERT_EQ(primary.size(), size_t(32) * 24);
    ASSERT_EQ(shadow.size(), primary.size());
    EXPECT_TRUE(f.cost.of(CostKind::EdgeTests).empty());
    for (uint32_t n : primary) ASSERT_EQ(n, scene.primitive_count());
    const Counters &k = f.counters, &e = f.cost.elsewhere;
    EXPECT_GT(sum(shadow), 0u);
    EXPECT_EQ(sum(primary) + sum(shadow) + e.intersection_tests, k.intersection_tests);
    EXPECT_EQ(e.depth_tests_passed + e.depth_tests_failed, k.depth_tests_passed + k.depth_tests_failed);
    EXPECT_EQ(e.shadow_rays, k.shadow_rays);
    // No shadow tests at a pixel that shows nothing.
    for (size_t i = 0; i < shadow.size(); ++i)
      if (f.prim[i] == kNoPrim) {
        ASSERT_EQ(shadow[i], 0u) << "pixel " << i;
      }
  }
}

}  // namespace
}  // namespace rastray::raster
