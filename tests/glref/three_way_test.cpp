// Three-way agreement on every asset scene at 256 x 256: the software rasterizer, the raycaster and Mesa.
// Each pair's bound says where its differences come from.
#include <gtest/gtest.h>

#include <cstdio>

#include "compare/diff.h"
#include "glref/gl_depth.h"
#include "glref_test_util.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

constexpr int kSize = 256;

RenderOptions two_threads() {
  RenderOptions o;
  o.threads = 2;
  return o;
}

// The relative eye-depth step of GL's float depth at the farthest depth either frame covers: the largest
// quantization error a pixel can carry (gl_depth.h: about (z / n) 2^-24).
double relative_depth_step(const Scene& scene, const FrameBuffer& frame) {
  double z_max = 0;
  for (size_t i = 0; i < frame.prim.size(); ++i)
    if (frame.prim[i] != kNoPrim) z_max = std::max(z_max, double(frame.depth[i]));
  const Camera& c = scene.camera;
  return glref::depth_step(z_max, c.near_plane, c.far_plane) / z_max;
}

class GlrefThreeWay : public ::testing::TestWithParam<std::string> {};

TEST_P(GlrefThreeWay, RasterRaytraceAndGlAgree) {
  Scene scene = test::asset_scene(GetParam(), kSize, kSize);
  RenderOptions options = two_threads();
  FrameBuffer raster = render_with("raster", scene, options).frame;
  FrameBuffer raytrace = render_with("raytrace", scene, options).frame;
  RenderRun gl_run = render_with("gl", scene, options);
  const FrameBuffer& gl = gl_run.frame;
  ASSERT_FALSE(test::has_nan(gl));
  test::ScreenEdges edges(scene, options);

  // raster vs gl: the same triangles (spheres tessellated alike), the same shadow-map method; only the
  // arithmetic differs. Coverage and prim ids may differ only where a pixel centre lies within llvmpipe's
  // vertex-snapping band of an edge (a float-setup driver such as softpipe has no such band but may give
  // exact ties to the other side, so there the band is the same size for simplicity).
  DiffReport rg = diff(raster, gl);
  ASSERT_GT(rg.covered_a, 0u);
  EXPECT_LE(double(rg.coverage_mismatch), 1e-4 * double(rg.covered_a)) << GetParam();
  size_t outside_band = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      size_t i = raster.index(x, y);
      if (raster.prim[i] == gl.prim[i]) continue;
      double d = edges.distance_to_edge(x, y, raster.prim[i], gl.prim[i]);
      if (d > test::kSnapBand) {
        ++outside_band;
        ADD_FAILURE() << GetParam() << ": pixel " << x << "," << y << " raster prim " << raster.prim[i] << ", gl prim "
                      << gl.prim[i] << ", nearest edge " << d << " px away";
      }
      if (outside_band > 5) return;
    }
  // Depth where both see the same primitive: within GL's quantization. Rounding d to float is half a step;
  // llvmpipe also interpolates d in float across the triangle, a few ulps more: 4 steps at the farthest depth.
  double step = relative_depth_step(scene, gl);
  // A tessellated shape is many triangles under one id: within the snap band of an edge between two of them,
  // the two rasterizers may take the neighbour, whose plane is steep there (a cylinder's cap seen edge-on, the
  // triangles at a silhouette). Those pixels must lie within the band; the bounds below hold for the rest.
  size_t band = 0;
  FrameBuffer gl_outside_band = gl;
  for (size_t i = 0; i < raster.prim.size(); ++i) {
    if (raster.prim[i] == kNoPrim || raster.prim[i] != gl.prim[i] || raster.prim[i] < scene.triangles.size()) continue;
    double rel = std::fabs(raster.depth[i] - gl.depth[i]) / std::max(raster.depth[i], gl.depth[i]);
    if (rel <= 4 * step) continue;
    const int x = int(i % kSize), y = int(i / kSize);
    EXPECT_LE(edges.distance_to_edge(x, y, raster.prim[i], raster.prim[i]), test::kSnapBand)
        << GetParam() << ": pixel " << x << "," << y << " same shape, depth rel " << rel;
    gl_outside_band.prim[i] = kNoPrim;
    ++band;
  }
  EXPECT_LE(double(band), 1e-3 * double(rg.covered_a)) << GetParam();
  test::SamePrimDepth same = test::same_prim_depth(raster, gl_outside_band);
  EXPECT_LE(same.max, 4 * step) << GetParam();
  // The mean: half a step of rounding, plus llvmpipe's float interpolation of the depth plane, which across a
  // triangle spanning the frame (the torus scene's floor, seen at a grazing angle, alone: 1.4 steps) is biased
  // by about a step: 2 steps.
  EXPECT_LE(same.mean, 2 * step) << GetParam();
  EXPECT_LE(rg.depth_rel.mean, 1e-4) << GetParam();  // silhouette pixels where the prim differs included
  // Colour: the same shading formula in float; the differences are shadow-map texels that the two
  // rasterizers fill differently near an edge (the same snapping, seen from the light): under 1% of pixels.
  EXPECT_LE(test::color_differing_fraction(raster, gl, 2), 0.01) << GetParam();

  // raytrace vs gl: analytic spheres against their tessellation (as raster vs raytrace), shadow rays against
  // a shadow map: coverage equal but within the band and at sphere silhouettes.
  DiffReport tg = diff(raytrace, gl);
  EXPECT_LE(double(tg.coverage_mismatch), 1e-4 * double(tg.covered_a) + 8.0 * double(scene.spheres.size()))
      << GetParam();
  EXPECT_LE(tg.depth_rel.mean, scene.spheres.empty() ? 1e-4 : 2e-4) << GetParam();

  std::printf(
      "%s %dx%d: raster-gl coverage %llu prim %llu, same-prim depth rel mean %.3g max %.3g (step %.2g); "
      "raytrace-gl coverage %llu prim %llu depth rel mean %.3g\n",
      GetParam().c_str(), kSize, kSize, (unsigned long long)rg.coverage_mismatch, (unsigned long long)rg.prim_mismatch,
      same.mean, same.max, step, (unsigned long long)tg.coverage_mismatch, (unsigned long long)tg.prim_mismatch,
      tg.depth_rel.mean);
}

INSTANTIATE_TEST_SUITE_P(Assets, GlrefThreeWay, ::testing::ValuesIn(test::asset_scene_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace rastray
