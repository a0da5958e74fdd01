// The same input gives bit-identical outputs across runs and thread counts: colour, depth and
// primitive id of every pixel, and the work counters, for all four loops at 1, 2 and 4 threads.
#include <gtest/gtest.h>

#include <cstring>

#include "common/scene/load/scene_loader.h"
#include "common/scene/scene_builder.h"
#include "common/scene/shapes.h"
#include "renderers/renderers.h"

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
template <typename T, typename A>
bool same_bits(const std::vector<T, A>& a, const std::vector<T, A>& b) {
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

// The rasterizer bins in parallel, over groups of set-up chunks whose number grows with the thread count
// (four a thread). Two overlapping spheres of 89 700 triangles each make 44 chunks, so 1, 2 and 4 threads bin
// them in 4, 8 and 16 groups; the depth tests' pass and fail counts depend on the order the triangles meet
// each pixel in, so equal counters mean every tile saw its triangles in the same (scene) order.
TEST(Determinism, RasterBinningKeepsSceneOrderOnALargeMesh) {
  Scene scene;
  scene.materials.push_back(Material{});
  append_mesh(scene, shapes::uv_sphere(glm::dvec3(0), 1.0, 300), glm::dmat4(1.0), 0);
  append_mesh(scene, shapes::uv_sphere(glm::dvec3(0.6, 0.2, 0.3), 0.9, 300), glm::dmat4(1.0), 0);
  finish_scene(scene);
  frame_bare_mesh(scene, 256, 192);
  ASSERT_GT(scene.triangles.size(), 8u * 4096u * 4u);  // more chunks than 4 threads' 16 groups
  RenderOptions options;
  options.threads = 1;
  FrameBuffer reference = render_with("raster", scene, options).frame;
  ASSERT_GT(reference.counters.depth_tests_failed, 0u) << "the spheres should hide each other";
  for (int threads : {2, 4}) {
    options.threads = threads;
    FrameBuffer frame = render_with("raster", scene, options).frame;
    SCOPED_TRACE(std::to_string(threads) + " threads");
    EXPECT_TRUE(same_bits(frame.color, reference.color));
    EXPECT_TRUE(same_bits(frame.depth, reference.depth));
    EXPECT_TRUE(same_bits(frame.prim, reference.prim));
    EXPECT_EQ(frame.counters.depth_tests_passed, reference.counters.depth_tests_passed);
    EXPECT_EQ(frame.counters.depth_tests_failed, reference.counters.depth_tests_failed);
    EXPECT_EQ(frame.counters.intersection_tests, reference.counters.intersection_tests);
  }
}

INSTANTIATE_TEST_SUITE_P(FourLoops, Determinism,
                         ::testing::Values(LoopCase{"raster", 160, 120}, LoopCase{"raytrace", 160, 120},
                                           LoopCase{"raster-naive", 64, 48}, LoopCase{"raytrace-naive", 64, 48}),
                         [](const ::testing::TestParamInfo<LoopCase>& info) {
                           std::string name = info.param.renderer;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace rastray
