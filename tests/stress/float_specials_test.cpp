// The float-special stress scenes (issue 30; docs/stiff_cases.md, case 25): a vertex
// at z = 1e-45 (a denormal) beside signed zeros, sixteen triangles 1e-38 across, a soup of 200 within 1e-36,
// and a torus mesh of radii 1e-300 and 1e-30. Each of them crashed the BVH build (exit 139 in render, compare,
// step...). Every loop now draws them in both precisions, the raycaster's stepping cursor run to the end gives
// its render, and each --accel rung gives raytrace-naive's frame (tests/stress/accel_ladder_test.cpp, which
// takes every stress scene). And the loaders' degenerate-triangle test drops exactly the zero-area triangles.
#include <gtest/gtest.h>

#include <cfloat>

#include "common/scene/scene_builder.h"
#include "renderers/loop_cursors.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

size_t covered(const FrameBuffer& f) {
  size_t n = 0;
  for (uint32_t p : f.prim) n += p != kNoPrim;
  return n;
}

class FloatSpecialScene : public ::testing::TestWithParam<const char*> {};

TEST_P(FloatSpecialScene, EveryLoopDrawsItInBothPrecisions) {
  const Scene s = test::stress_scene(GetParam(), 48, 36);
  for (Precision precision : {Precision::Double, Precision::Float}) {
    RenderOptions o;
    o.threads = 2;
    o.precision = precision;
    const char* p = precision == Precision::Float ? " float" : " double";
    const FrameBuffer naive = render_with("raytrace-naive", s, o).frame;
    // The scenes are framed to fill a good part of the frame (at 48 x 36: 170 to 1100 pixels).
    EXPECT_GT(covered(naive), 150u) << p;
    EXPECT_FALSE(test::has_nan(naive)) << p;
    const FrameBuffer fast = render_with("raytrace", s, o).frame;
    EXPECT_TRUE(test::frames_identical(naive, fast)) << "raytrace" << p;
    // The rasterizers draw the same scene by their own rules (coverage may differ at edges by the fill rule):
    // the same number of pixels within 2 %.
    for (const char* r : {"raster", "raster-naive"}) {
      const FrameBuffer f = render_with(r, s, o).frame;
      EXPECT_FALSE(test::has_nan(f)) << r << p;
      EXPECT_NEAR(double(covered(f)), double(covered(naive)), 0.02 * double(covered(naive))) << r << p;
    }
    // `rastray step --renderer raytrace`: the cursor run to the end is the render, bit for bit.
    std::unique_ptr<LoopCursor> cursor = make_loop_cursor("raytrace", s, o);
    cursor->advance(StepUnit::Inner, 100);
    cursor->advance(StepUnit::End);
    EXPECT_TRUE(test::frames_identical(fast, cursor->frame())) << "raytrace cursor" << p;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, FloatSpecialScene,
                         ::testing::Values("denormal_vertex", "tiny_1e-38", "soup_1e-36", "torus_mesh_1e-30"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

// One triangle through append_mesh (what every loader calls): kept, or dropped as zero-area?
bool kept(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  Scene s;
  s.materials.push_back(Material{});
  MeshData m;
  m.positions = {a, b, c};
  m.triangles = {{0, 1, 2}};
  append_mesh(s, m, glm::dmat4(1.0), 0);
  return s.triangles.size() == 1 && s.degenerate_triangles == 0;
}

// The test is exact: a sliver of area 5e-11 whose cross product in double rounds to zero (its vertices 20
// orders of magnitude apart: b - a and c - a lose the 1e-10) stays; collinear and repeated vertices at any
// magnitude go, denormal or near FLT_MAX.
TEST(DegenerateTriangles, OnlyExactlyZeroAreaIsDropped) {
  const double X = 1e10, eps = double(1e-10f);
  EXPECT_TRUE(kept({eps, 0, 0}, {X, 1, 0}, {2 * X, 2, 0})) << "a sliver whose double cross product is 0";
  EXPECT_TRUE(kept({0, 0, 0}, {FLT_TRUE_MIN, 0, 0}, {0, FLT_TRUE_MIN, 0})) << "a denormal right triangle";
  EXPECT_TRUE(kept({-FLT_MAX, -FLT_MAX, 0}, {FLT_MAX, -FLT_MAX, 0}, {0, FLT_MAX, 0})) << "the largest floats";
  EXPECT_FALSE(kept({eps, 0, 0}, {X, 1, 0}, {X, 1, 0})) << "a repeated vertex";
  EXPECT_FALSE(
      kept({0, 0, 0}, {FLT_TRUE_MIN, FLT_TRUE_MIN, 0}, {2 * double(FLT_TRUE_MIN), 2 * double(FLT_TRUE_MIN), 0}))
      << "collinear denormals";
  EXPECT_FALSE(kept({-FLT_MAX, 0, -FLT_MAX}, {0, 0, 0}, {FLT_MAX, 0, FLT_MAX})) << "collinear through the origin";
  EXPECT_FALSE(kept({1e-30, 1, 2}, {1e-30, 1, 2}, {1e-30, 1, 2})) << "one point";
}

}  // namespace
}  // namespace rastray
