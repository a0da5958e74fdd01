// The same input gives bit-identical outputs across runs and thread counts: colour, depth and
// primitive id of every pixel, and the work counters, for all four loops at 1, 2 and 4 threads.
#include <gtest/gtest.h>

#include <cstring>

#include "cli/renderers/renderers.h"
#include "common/scene_loader.h"

namespace rastray {
namespace {

struct LoopCase {
  const char* renderer;
  int width, height;  // the naive loops test every triangle at every pixel: kept small
};

class Determinism : public ::testing::TestWithParam<LoopCase> {};

FrameBuffer render_at(const LoopCase& c, int threads) {
  Scene scene = default_scene();
  resize_camera(scene, c.width, c.height);
  RenderOptions options;
  options.threads = threads;
  return render_with(c.renderer, scene, options).frame;
}

// Bitwise, so that -0 against +0 or two different NaNs count as different too.
template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST_P(Determinism, BitIdenticalAcrossThreadCountsAndRuns) {
  const LoopCase& c = GetParam();
  FrameBuffer reference = render_at(c, 1);
  ASSERT_EQ(reference.width, c.width);
  ASSERT_GT(reference.covered_count(), 0u) << "the default scene should cover pixels";
  for (int threads : {1, 2, 4}) {
    FrameBuffer frame = render_at(c, threads);
    SCOPED_TRACE(std::string(c.renderer) + " with " + std::to_string(threads) + " thread(s)");
    EXPECT_TRUE(same_bits(frame.color, reference.color)) << "colour differs";
    EXPECT_TRUE(same_bits(frame.depth, reference.depth)) << "depth differs";
    EXPECT_TRUE(same_bits(frame.prim, reference.prim)) << "primitive ids differ";
    const Counters &k = frame.counters, &r = reference.counters;
    EXPECT_EQ(k.intersection_tests, r.intersection_tests);
    EXPECT_EQ(k.depth_tests_passed, r.depth_tests_passed);
    EXPECT_EQ(k.depth_tests_failed, r.depth_tests_failed);
    EXPECT_EQ(k.shadow_rays, r.shadow_rays);
    EXPECT_EQ(k.bvh_nodes_visited, r.bvh_nodes_visited);
  }
}

INSTANTIATE_TEST_SUITE_P(FourLoops, Determinism,
                         ::testing::Values(LoopCase{"raster", 160, 120}, LoopCase{"raytrace", 160, 120},
                                           LoopCase{"raster-naive", 64, 48}, LoopCase{"raytrace-naive", 64, 48}),
                         [](const ::testing::TestParamInfo<LoopCase>& info) {
                           std::string name = info.param.renderer;
                           for (char& ch : name) if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace rastray
