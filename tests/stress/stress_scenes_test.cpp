// The stress scenes of assets/scenes/stress (docs/stiff_cases.md): what must hold in every loop and variant.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "common/geometry/ray_triangle.h"
#include "common/scene/load/scene_loader.h"
#include "common/shading/drawn_triangles.h"
#include "common/shading/primitive_hit.h"
#include "common/util/errors.h"
#include "compare/diff.h"
#include "raster/triangle_setup.h"
#include "renderers/renderers.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

RenderOptions variant(RayTriangleMethod m, Precision p) {
  RenderOptions o;
  o.threads = 2;
  o.ray_triangle = m;
  o.precision = p;
  return o;
}

const std::vector<std::pair<RayTriangleMethod, Precision>> kMethods = {
    {RayTriangleMethod::Watertight, Precision::Double},     {RayTriangleMethod::Watertight, Precision::Float},
    {RayTriangleMethod::MollerTrumbore, Precision::Double}, {RayTriangleMethod::MollerTrumbore, Precision::Float},
    {RayTriangleMethod::Planar, Precision::Double},         {RayTriangleMethod::Planar, Precision::Float}};

// Every stress scene, every fast loop, every ray-triangle variant: no NaN, no crash.
class StressNoNan : public ::testing::TestWithParam<std::string> {};
TEST_P(StressNoNan, InEveryVariant) {
  Scene s = test::stress_scene(GetParam(), 64, 48);
  for (const auto& [m, p] : kMethods) {
    for (const char* r : {"raster", "raytrace"}) {
      FrameBuffer f = render_with(r, s, variant(m, p)).frame;
      EXPECT_FALSE(test::has_nan(f)) << r << " method " << int(m) << " precision " << int(p);
    }
  }
}
INSTANTIATE_TEST_SUITE_P(Scenes, StressNoNan,
                         ::testing::Values("slivers", "pixel_centre_grid", "grazing", "offset_1e5", "offset_1e7",
                                           "depth_range", "coplanar", "near_plane", "shadow_acne",
                                           "shadow_offset_1e7", "shadow_scale_1e-6", "torus_thin", "torus_1e5",
                                           "analytic_extremes"));

// The stiff analytic shapes (a torus with r / R = 1e-3, tori 1e5 from the origin, and degenerate extremes:
// radii of 1e-30 and 1e17, a spindle torus, a zero-length capsule, a 1e-140-long cylinder) under every root
// finder and bound: no NaN, no crash, no hang (every finder's loop is bounded).
TEST(StressAnalytic, EveryRootFinderAndBound) {
  for (const char* name : {"torus_thin", "torus_1e5", "analytic_extremes"}) {
    Scene s = test::stress_scene(name, 48, 36);
    for (const auto& [finder, finder_name] : kRootFinderNames)
      for (const auto& [bound, bound_name] : kRootBoundNames) {
        RenderOptions o;
        o.threads = 2;
        o.roots.method = finder;
        o.roots.bound = bound;
        EXPECT_FALSE(test::has_nan(render_with("raytrace", s, o).frame)) << name << " " << finder_name << " " << bound_name;
      }
    for (int level : {3, 8, 64}) {
      RenderOptions o;
      o.tessellation = level;
      EXPECT_FALSE(test::has_nan(render_with("raster", s, o).frame)) << name << " tessellation " << level;
    }
  }
}

// Zero-area, repeated-vertex and collinear triangles are skipped with a count; slivers 1e-6 wide and the
// needles (aspect 80 to 2.5e4) stay and are hit by rays aimed inside them.
TEST(StressSlivers, DegenerateSkippedSliversKeptAndHit) {
  Scene s = test::stress_scene("slivers");
  EXPECT_EQ(s.degenerate_triangles, 3);
  ASSERT_EQ(s.triangles.size(), 14u);
  geometry::RayTriangleTest test;
  for (uint32_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& tri = s.triangles[t];
    glm::dvec3 a = s.positions[tri.v[0]], b = s.positions[tri.v[1]], c = s.positions[tri.v[2]];
    glm::dvec3 inside = (a + b + c) / 3.0;  // the centroid: 3e-7 from a sliver's long edges
    geometry::Ray ray{inside + glm::dvec3(0, 0, 3), {0, 0, -1}};
    auto h = intersect_primitive(s, test, t, ray, 0, 10);
    ASSERT_TRUE(h) << "sliver " << t;
    EXPECT_FALSE(std::isnan(h->b1) || std::isnan(h->b2));
  }
}

// The scene shows something: the needles cover pixel centres at its own size and at 48x36, the same ones
// in both loops (they sample pixel centres, and a needle's centres are far from its edges' rounding).
TEST(StressSlivers, NeedlesCoverPixelsAtEverySize) {
  for (auto [w, h, at_least] : {std::tuple{0, 0, 200}, std::tuple{48, 36, 4}}) {
    Scene s = w ? test::stress_scene("slivers", w, h) : test::stress_scene("slivers");
    RenderOptions o;
    o.threads = 2;
    const FrameBuffer raster = render_with("raster", s, o).frame, ray = render_with("raytrace", s, o).frame;
    EXPECT_GE(raster.covered_count(), size_t(at_least)) << s.camera.width << "x" << s.camera.height;
    EXPECT_EQ(raster.covered_count(), ray.covered_count()) << s.camera.width << "x" << s.camera.height;
  }
}

// Vertices on pixel centres: the rasterizer covers every pixel centre of the screen exactly once, the
// watertight raycaster hits exactly one triangle per pixel, and the two agree on coverage everywhere.
TEST(StressPixelCentreGrid, EveryPixelExactlyOnceInBothLoops) {
  Scene s = test::stress_scene("pixel_centre_grid");
  CameraFrame cam(s.camera);
  RenderOptions o;
  std::vector<RasterTriangle> tris = raster_triangles(s, cam, o);
  std::vector<int> raster_count(size_t(cam.width) * cam.height, 0), ray_count(raster_count.size(), 0);
  geometry::RayTriangleTest test;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    raster::ScreenTriangle st[2];
    int made = raster::setup_triangle(tris[t], t, cam, st);
    for (int k = 0; k < made; ++k)
      for (int y = st[k].y0; y <= st[k].y1; ++y)
        for (int x = st[k].x0; x <= st[k].x1; ++x)
          raster_count[size_t(y) * cam.width + x] += raster::coverage(st[k], {x + 0.5, y + 0.5}).inside;
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x)
        ray_count[size_t(y) * cam.width + x] += bool(intersect_primitive(s, test, t, camera_ray(cam, x, y), 0, 100));
  }
  size_t raster_bad = 0, ray_bad = 0;
  for (size_t i = 0; i < raster_count.size(); ++i) {
    raster_bad += raster_count[i] != 1;
    ray_bad += ray_count[i] != 1;
  }
  EXPECT_EQ(raster_bad, 0u);
  EXPECT_EQ(ray_bad, 0u);
  DiffReport d = diff(render_with("raster", s, o).frame, render_with("raytrace", s, o).frame);
  EXPECT_EQ(d.coverage_mismatch, 0u);
}

// The same counts for the non-watertight methods: the lesson (expected non-zero, printed, not asserted).
TEST(StressPixelCentreGrid, OtherMethodsPrintTheirCracks) {
  Scene s = test::stress_scene("pixel_centre_grid");
  CameraFrame cam(s.camera);
  for (const auto& [m, p] : kMethods) {
    geometry::RayTriangleTest test{m, p};
    size_t misses = 0, doubles = 0;
    for (int y = 0; y < cam.height; ++y) {
      for (int x = 0; x < cam.width; ++x) {
        int n = 0;
        for (uint32_t t = 0; t < s.triangles.size(); ++t)
          n += bool(intersect_primitive(s, test, t, camera_ray(cam, x, y), 0, 100));
        misses += n == 0;
        doubles += n > 1;
      }
    }
    std::printf("method %d precision %d: %zu false misses, %zu double hits of %d pixels\n", int(m), int(p), misses,
                doubles, cam.width * cam.height);
    if (m == RayTriangleMethod::Watertight) {
      EXPECT_EQ(misses, 0u);
      EXPECT_EQ(doubles, 0u);
    }
  }
}

// A million sub-pixel triangles in a small patch: both fast loops agree and nothing is lost.
TEST(StressMillion, SubPixelTrianglesAgree) {
  Scene s = test::stress_scene("million_subpixel", 96, 72);
  ASSERT_GT(s.triangles.size(), 1000000u);
  RenderOptions o;
  o.threads = 2;
  DiffReport d = diff(render_with("raster", s, o).frame, render_with("raytrace", s, o).frame);
  EXPECT_GT(d.covered_a, 50u);
  EXPECT_EQ(d.coverage_mismatch, 0u);
  EXPECT_LE(d.depth_rel.mean, 1e-7);  // float depth rounding only
}

// Triangles crossing the near plane are clipped, not flipped; triangles behind the eye draw nothing.
TEST(StressNearPlane, ClippedNotFlipped) {
  Scene s = test::stress_scene("near_plane", 160, 120);
  RenderOptions o;
  o.threads = 2;
  FrameBuffer raster = render_with("raster", s, o).frame, ray = render_with("raytrace", s, o).frame;
  DiffReport d = diff(raster, ray);
  EXPECT_EQ(d.coverage_mismatch, 0u);
  EXPECT_EQ(d.prim_mismatch, 0u);
  // The triangle behind the eye (primitive 3) appears nowhere.
  for (uint32_t p : raster.prim) EXPECT_NE(p, 3u);
  // Depth is never below the near plane.
  for (float z : raster.depth) EXPECT_TRUE(std::isinf(z) || z >= 0.1f * (1 - 1e-6f));
}

// Far from the origin float runs out of bits: at 1e7 (spacing 1.0) the boxes collapse to zero area and are
// dropped with a count; at 1e5 (spacing 2^-7) the scene survives and the loops still agree off the sphere.
TEST(StressOffset, FloatSpacingFarFromTheOrigin) {
  Scene near = test::stress_scene("offset_1e5"), far = test::stress_scene("offset_1e7");
  EXPECT_EQ(near.degenerate_triangles, 0);
  EXPECT_GT(far.degenerate_triangles, 0);
  RenderOptions o;
  o.threads = 2;
  resize_camera(near, 96, 96);
  DiffReport d = diff(render_with("raster", near, o).frame, render_with("raytrace", near, o).frame);
  // Mismatches only at the sphere silhouette (tessellation) and where two surfaces are within float spacing.
  EXPECT_LE(d.coverage_mismatch, 40u);
}

// NaN and Inf coordinates are rejected at load with the file named.
TEST(StressNanInf, RejectedAtLoad) {
  for (const char* f : {"nan_vertex.obj", "inf_vertex.obj"}) {
    try {
      load_scene(test::asset(std::string("scenes/stress/") + f));
      ADD_FAILURE() << f << " loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace rastray
