// The fast rasterizer's variants on the stress scenes (issue 4): edge arithmetic, the top-left rule,
// affine interpolation and the depth buffer's format, each against the property it is there to show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/scene/load/scene_loader.h"
#include "common/shading/drawn_triangles.h"
#include "compare/diff.h"
#include "raster/edge_arithmetic.h"
#include "raster/triangle_setup.h"
#include "renderers/renderers.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

const char* edge_name(EdgeFunctions e) {
  switch (e) {
    case EdgeFunctions::Double:
      return "double";
    case EdgeFunctions::Float:
      return "float";
    case EdgeFunctions::Fixed4:
      return "fixed4";
    case EdgeFunctions::Fixed8:
      return "fixed8";
  }
  return "?";
}

// How many screen triangles cover each pixel centre, by the set-up and coverage test of `rules`.
std::vector<int> coverage_counts(const Scene& s, const raster::PixelRules& rules) {
  CameraFrame cam(s.camera);
  std::vector<RasterTriangle> tris = raster_triangles(s, cam, RenderOptions{});
  std::vector<int> count(size_t(cam.width) * cam.height, 0);
  for (uint32_t t = 0; t < tris.size(); ++t) {
    raster::ScreenTriangle st[2];
    int made = raster::setup_triangle(tris[t], t, cam, st, rules);
    for (int k = 0; k < made; ++k)
      for (int y = st[k].y0; y <= st[k].y1; ++y)
        for (int x = st[k].x0; x <= st[k].x1; ++x)
          count[size_t(y) * cam.width + x] += raster::coverage(st[k], {x + 0.5, y + 0.5}, rules.edges).inside;
  }
  return count;
}

// Pixel centres covered by no triangle (cracks) and by more than one (double hits).
struct Tally {
  size_t holes = 0, doubles = 0;
};
Tally tally(const std::vector<int>& count) {
  Tally t;
  for (int c : count) {
    t.holes += c == 0;
    t.doubles += c > 1;
  }
  return t;
}

// Does pixel centre (x + 0.5, y + 0.5) lie on an edge of the pixel-centre grid (scripts/make_stress_scenes.py:
// grid lines every 4 pixels through pixel centres, starting one cell left of and above the screen, each cell
// split along the diagonal from its top-left corner when its list indices i + j are even, else the other one)?
bool on_grid_edge(int x, int y) {
  int u = x % 4, v = y % 4;
  int i = x / 4 + 1, j = y / 4 + 1;  // the cell's indices in the script's vertex lists
  return u == 0 || v == 0 || ((i + j) % 2 == 0 ? u == v : u + v == 4);
}

// Exact arithmetic is watertight: with the top-left rule, every pixel centre of the pixel-centre grid is
// covered exactly once by exact double and by both fixed-point variants (the snapped vertices are shared
// by the neighbours, and integer edge functions are exactly antisymmetric). Plain float is printed.
TEST(RasterVariantsPixelCentreGrid, ExactArithmeticCoversEachPixelOnce) {
  Scene s = test::stress_scene("pixel_centre_grid");
  for (EdgeFunctions e : {EdgeFunctions::Double, EdgeFunctions::Float, EdgeFunctions::Fixed4, EdgeFunctions::Fixed8}) {
    raster::PixelRules rules;
    rules.edges = e;
    std::vector<int> count = coverage_counts(s, rules);
    const auto [holes, doubles] = tally(count);
    std::printf("edges %s, top-left on: %zu holes, %zu double hits of %zu pixels\n", edge_name(e), holes, doubles,
                count.size());
    if (e != EdgeFunctions::Float) {
      EXPECT_EQ(holes, 0u) << edge_name(e);
      EXPECT_EQ(doubles, 0u) << edge_name(e);
    }
  }
}

// Top-left rule off: a centre exactly on an edge counts for both sides. With fixed point every vertex sits
// exactly on its pixel centre, so the pixels drawn more than once are exactly the centres on grid edges
// (a quarter of the columns, a quarter of the rows and one diagonal per cell), all others once. In double the
// projected vertices are only within rounding of the centres, so fewer ties are exact: printed, at most those.
TEST(RasterVariantsPixelCentreGrid, TopLeftOffDoubleCoversTheSharedEdges) {
  Scene s = test::stress_scene("pixel_centre_grid");
  const int w = s.camera.width, h = s.camera.height;
  size_t on_edges = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) on_edges += on_grid_edge(x, y);
  for (EdgeFunctions e : {EdgeFunctions::Double, EdgeFunctions::Fixed4, EdgeFunctions::Fixed8}) {
    raster::PixelRules rules;
    rules.edges = e;
    rules.top_left = false;
    std::vector<int> count = coverage_counts(s, rules);
    size_t holes = 0, doubles = 0, wrong = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        int c = count[size_t(y) * w + x];
        holes += c == 0;
        doubles += c > 1;
        wrong += (c > 1) != on_grid_edge(x, y);
      }
    }
    std::printf("edges %s, top-left off: %zu double hits (%zu centres on edges), %zu holes\n", edge_name(e), doubles,
                on_edges, holes);
    EXPECT_EQ(holes, 0u) << edge_name(e);  // counting both sides can only add
    if (e == EdgeFunctions::Double) {
      EXPECT_LE(doubles, on_edges);
    } else {
      EXPECT_EQ(wrong, 0u) << edge_name(e);
      EXPECT_EQ(doubles, on_edges) << edge_name(e);
    }
  }
}

// A jittered mesh (vertices anywhere, not on the grid): exact double and fixed point still cover each pixel
// centre once; plain float's non-antisymmetric rounding is the lesson (printed).
TEST(RasterVariantsJitteredMesh, ExactArithmeticStaysWatertight) {
  Scene s = test::stress_scene("pixel_centre_grid");
  // Move each interior vertex by a fixed pseudo-random fraction of a pixel: edges through arbitrary points.
  uint64_t state = 0x9e3779b97f4a7c15ull;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53) - 0.5;
  };
  const double pixel = 2 * std::tan(glm::radians(s.camera.fovy_deg) / 2) * 2.0 / s.camera.height;  // at distance 2
  for (glm::vec3& p : s.positions) p += glm::vec3(float(next() * 1.5 * pixel), float(next() * 1.5 * pixel), 0.0f);
  for (EdgeFunctions e : {EdgeFunctions::Double, EdgeFunctions::Float, EdgeFunctions::Fixed4, EdgeFunctions::Fixed8}) {
    raster::PixelRules rules;
    rules.edges = e;
    std::vector<int> count = coverage_counts(s, rules);
    const auto [holes, doubles] = tally(count);
    std::printf("jittered, edges %s: %zu holes, %zu double hits\n", edge_name(e), holes, doubles);
    if (e != EdgeFunctions::Float) {
      EXPECT_EQ(holes, 0u) << edge_name(e);
      EXPECT_EQ(doubles, 0u) << edge_name(e);
    }
  }
}

RenderOptions with_depth(DepthFormat f) {
  RenderOptions o;
  o.threads = 2;
  o.depth_format = f;
  return o;
}

// near = 1e-3, far = 1e6: two planes 1e-4 apart at distance 50 and boxes 5e5 away. In window depth
// z_w = f/(f-n) (1 - n/z) the planes are n dz / z^2 = 4e-11 apart, against a float spacing of 6e-8 near 1 and
// a 24-bit step of 6e-8: both store the same value for the two planes (a tie, which the lower primitive id,
// the far plane, wins) and z-fight over the whole near plane. Reversed float stores 1 - z_w ~ n/z = 2e-5,
// where float's spacing is 1.8e-12: the planes are ~20 steps apart and resolve. Counted against the exact
// eye depth: reversed float must stay within rounding at the silhouettes (<= 1 % of the pixels), and float z
// and 24-bit z must lose nearly all of the near quad (>= 90 % of its pixels; the rest are pixels where the
// rounding happens to separate the two) and at least 10 times as many pixels as reversed.
TEST(RasterVariantsDepthRange, ReversedFloatZResolvesWhatFloatAnd24BitZFight) {
  Scene s = test::stress_scene("depth_range");
  FrameBuffer exact = render_with("raster", s, with_depth(DepthFormat::EyeDouble)).frame;
  // The near plane's pixels: the second quad's two triangles (primitives 2 and 3) in the exact frame.
  const uint64_t near_quad =
      std::count_if(exact.prim.begin(), exact.prim.end(), [](uint32_t p) { return p == 2 || p == 3; });
  ASSERT_GT(near_quad, 400u);
  std::map<DepthFormat, uint64_t> mismatches;
  for (DepthFormat f : {DepthFormat::Float, DepthFormat::ReversedFloat, DepthFormat::Int24}) {
    FrameBuffer frame = render_with("raster", s, with_depth(f)).frame;
    DiffReport d = diff(frame, exact);
    EXPECT_EQ(d.coverage_mismatch, 0u);  // the format changes which surface wins, never whether one does
    mismatches[f] = d.prim_mismatch;
    std::printf("depth format %d: %llu primitive-id mismatches of %llu pixels\n", int(f),
                (unsigned long long)d.prim_mismatch, (unsigned long long)d.pixels);
  }
  const uint64_t pixels = uint64_t(s.camera.width) * s.camera.height;
  EXPECT_LE(mismatches[DepthFormat::ReversedFloat], pixels / 100);
  for (DepthFormat f : {DepthFormat::Float, DepthFormat::Int24}) {
    EXPECT_GE(mismatches[f], near_quad * 9 / 10) << int(f);  // nearly the whole near quad lost to the tie
    EXPECT_GE(mismatches[f], 10 * std::max<uint64_t>(1, mismatches[DepthFormat::ReversedFloat])) << int(f);
  }
}

// Affine interpolation is exact where 1/z is constant over a triangle (a plane facing the camera: the
// pixel-centre grid), and wrong on a textured cube seen at an angle (the texture swims), while coverage,
// primitive ids and depth stay those of the perspective-correct loop bit for bit (depth is interpolated as
// 1/z in both).
TEST(RasterVariantsAffine, SwimsOnlyWhereDepthVaries) {
  RenderOptions correct, affine;
  correct.threads = affine.threads = 2;
  affine.perspective_correct = false;
  Scene facing = test::stress_scene("pixel_centre_grid");
  DiffReport flat = diff(render_with("raster", facing, affine).frame, render_with("raster", facing, correct).frame);
  EXPECT_LE(flat.color.max, 1.0);  // 8-bit steps: rounding of equal values only
  Scene cube = test::asset_scene("textured_cube", 160, 120);
  FrameBuffer a = render_with("raster", cube, affine).frame, p = render_with("raster", cube, correct).frame;
  DiffReport d = diff(a, p);
  EXPECT_EQ(d.coverage_mismatch, 0u);
  EXPECT_EQ(d.prim_mismatch, 0u);
  EXPECT_EQ(d.depth_abs.max, 0.0);
  EXPECT_GT(d.color.max, 16.0);  // the texture visibly displaced
  std::printf("textured cube, affine vs perspective-correct: colour max %.0f, PSNR %.1f dB\n", d.color.max,
              d.color.psnr);
}

// Every rasterizer variant on every stress scene: no NaN in colour or depth.
class RasterVariantsNoNan : public ::testing::TestWithParam<std::string> {};
TEST_P(RasterVariantsNoNan, InEveryVariant) {
  Scene s = test::stress_scene(GetParam(), 64, 48);
  std::vector<std::pair<std::string, RenderOptions>> variants;
  for (EdgeFunctions e : {EdgeFunctions::Float, EdgeFunctions::Fixed4, EdgeFunctions::Fixed8}) {
    RenderOptions o;
    o.edge_functions = e;
    variants.push_back({edge_name(e), o});
  }
  RenderOptions o;
  o.top_left_rule = false;
  variants.push_back({"top-left off", o});
  o = RenderOptions{};
  o.perspective_correct = false;
  variants.push_back({"affine", o});
  for (DepthFormat f : {DepthFormat::Float, DepthFormat::ReversedFloat, DepthFormat::Int24}) {
    o = RenderOptions{};
    o.depth_format = f;
    variants.push_back({"depth format " + std::to_string(int(f)), o});
  }
  for (auto& [name, options] : variants) {
    options.threads = 2;
    EXPECT_FALSE(test::has_nan(render_with("raster", s, options).frame)) << name;
  }
}
INSTANTIATE_TEST_SUITE_P(Scenes, RasterVariantsNoNan,
                         ::testing::Values("slivers", "pixel_centre_grid", "grazing", "offset_1e5", "offset_1e7",
                                           "depth_range", "coplanar", "near_plane", "shadow_acne", "million_subpixel"));

}  // namespace
}  // namespace rastray
