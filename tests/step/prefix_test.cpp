// Part-way through, each loop's frame is a frame of its own kind: after K outer steps a rasterizer has drawn
// the first K triangles (exactly what rendering a scene of only those gives), a raycaster has finished the
// first K pixels in scan order (exactly as in the final image) and left the rest as background.
#include "step_test_util.h"

namespace rastray {
namespace {

using step_test::make_cursor;
using step_test::same_bits;

// The scene with only its first k triangles and no spheres.
Scene first_triangles(Scene s, size_t k) {
  s.triangles.resize(k);
  s.spheres.clear();
  return s;
}

void expect_same_visibility(const FrameBuffer& a, const FrameBuffer& b, bool colour) {
  EXPECT_TRUE(same_bits(a.prim, b.prim)) << "primitive ids differ";
  EXPECT_TRUE(same_bits(a.depth, b.depth)) << "depths differ";
  if (colour) {
    EXPECT_TRUE(same_bits(a.color, b.color)) << "colours differ";
  }
}

class StepRasterPrefix : public testing::TestWithParam<std::string> {};

TEST_P(StepRasterPrefix, FirstKTrianglesEqualAScreenOfThem) {
  for (const auto& [name, full] : step_test::test_scenes()) {
    // With shadows the cursor's colours are a preview (every light reaching); without, they are final.
    for (bool shadows : {true, false}) {
      Scene scene = shadows ? full : step_test::without_shadows(full);
      const size_t triangles = scene.triangles.size();
      for (size_t k : {size_t(0), size_t(1), triangles / 3, triangles - 1, triangles}) {
        SCOPED_TRACE(name + (shadows ? " with shadows" : " without shadows") + ", k = " + std::to_string(k));
        auto cursor = make_cursor(GetParam(), scene, RenderOptions{});
        cursor->advance(StepUnit::Outer, k);
        EXPECT_EQ(cursor->position().outer, k);
        FrameBuffer expected = render_with(GetParam(), first_triangles(scene, k), RenderOptions{}).frame;
        expect_same_visibility(cursor->frame(), expected, !shadows);
      }
    }
  }
}

// The whole loop, spheres included, before the Finish phase: visibility as render()'s, and with no
// shadows the colours too.
TEST_P(StepRasterPrefix, LoopDoneIsRenderBeforeShadows) {
  for (const auto& [name, full] : step_test::test_scenes()) {
    SCOPED_TRACE(name);
    Scene scene = step_test::without_shadows(full);
    auto cursor = make_cursor(GetParam(), scene, RenderOptions{});
    uint64_t outer = 0;
    while (cursor->position().phase == CursorPhase::Loop) {
      cursor->advance(StepUnit::Outer);
      ++outer;
    }
    EXPECT_EQ(cursor->position().phase, CursorPhase::Finish);
    EXPECT_EQ(outer, cursor->position().outer_total);
    expect_same_visibility(cursor->frame(), render_with(GetParam(), scene, RenderOptions{}).frame, true);
  }
}

INSTANTIATE_TEST_SUITE_P(Loops, StepRasterPrefix, testing::Values("raster", "raster-naive"),
                         [](const auto& info) { return info.param == "raster" ? "raster" : "raster_naive"; });

class StepRaytracePrefix : public testing::TestWithParam<std::string> {};

TEST_P(StepRaytracePrefix, FirstKPixelsFinalRestBackground) {
  for (const auto& [name, scene] : step_test::test_scenes()) {
    FrameBuffer final_frame = render_with(GetParam(), scene, RenderOptions{}).frame;
    const size_t pixels = final_frame.prim.size();
    for (size_t k : {size_t(0), size_t(1), size_t(scene.camera.width + 3), pixels / 2, pixels - 1, pixels}) {
      SCOPED_TRACE(name + ", k = " + std::to_string(k));
      auto cursor = make_cursor(GetParam(), scene, RenderOptions{});
      cursor->advance(StepUnit::Outer, k);
      // One test into pixel k: a pixel is written with its last test, and a hit takes more than one.
      if (k < pixels) cursor->advance(StepUnit::Inner);
      const FrameBuffer& f = cursor->frame();
      size_t wrong_done = 0, wrong_rest = 0;
      for (size_t i = 0; i < pixels; ++i) {
        bool same = f.prim[i] == final_frame.prim[i] &&
                    std::memcmp(&f.depth[i], &final_frame.depth[i], sizeof(float)) == 0 &&
                    std::memcmp(&f.color[i], &final_frame.color[i], sizeof(glm::vec3)) == 0;
        bool background = f.prim[i] == kNoPrim && f.depth[i] == kNoDepth && f.color[i] == scene.background;
        if (i < k)
          wrong_done += !same;
        else
          wrong_rest += !background;
      }
      EXPECT_EQ(wrong_done, 0u) << "of the first k pixels, differ from the final image";
      EXPECT_EQ(wrong_rest, 0u) << "of the others, are not background";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Loops, StepRaytracePrefix, testing::Values("raytrace", "raytrace-naive"),
                         [](const auto& info) { return info.param == "raytrace" ? "raytrace" : "raytrace_naive"; });

}  // namespace
}  // namespace rastray
