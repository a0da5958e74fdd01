// The heatmap colours are a documented contract (heatmap.h); check them exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/image/compose.h"
#include "common/image/heatmap.h"
#include "common/util/errors.h"

namespace rastray {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// One row of pixels: a and b each hit or miss, with given prims and depths.
struct Pixel {
  uint32_t prim_a;
  float depth_a;
  uint32_t prim_b;
  float depth_b;
};

std::pair<FrameBuffer, FrameBuffer> row_of(const std::vector<Pixel>& pixels) {
  FrameBuffer a(int(pixels.size()), 1), b(int(pixels.size()), 1);
  for (size_t i = 0; i < pixels.size(); ++i) {
    a.prim[i] = pixels[i].prim_a;
    a.depth[i] = pixels[i].depth_a;
    b.prim[i] = pixels[i].prim_b;
    b.depth[i] = pixels[i].depth_b;
  }
  return {a, b};
}

TEST(HeatmapColors, SpecialPixelsExactlyAsDocumented) {
  auto [a, b] = row_of({
      {1, 5.0f, 1, 5.0f},  // equal
      {1, 5.0f, kNoPrim, kInf},  // a only
      {kNoPrim, kInf, 2, 5.0f},  // b only
      {kNoPrim, kInf, kNoPrim, kInf},  // neither
      {1, 5.0f, 2, 5.0f},  // prim differs, same depth
      {1, 6.0f, 1, 5.0f},  // a farther by the full scale
      {1, 4.0f, 1, 5.0f},  // a nearer by the full scale
      {1, 6.0f, 2, 5.0f},  // prim differs but depth differs a lot: depth colour wins
  });
  Image8 h = depth_heatmap(a, b);  // auto scale: max |a - b| = 1
  EXPECT_EQ(h.width, 8);
  EXPECT_EQ(h.height, 1);
  EXPECT_EQ(h.get(0, 0), glm::u8vec3(128, 128, 128));
  EXPECT_EQ(h.get(1, 0), glm::u8vec3(255, 0, 255));
  EXPECT_EQ(h.get(2, 0), glm::u8vec3(255, 255, 0));
  EXPECT_EQ(h.get(3, 0), glm::u8vec3(16, 16, 16));
  EXPECT_EQ(h.get(4, 0), glm::u8vec3(0, 255, 255));
  EXPECT_EQ(h.get(5, 0), kHeatPositiveEnd);
  EXPECT_EQ(h.get(6, 0), kHeatNegativeEnd);
  EXPECT_EQ(h.get(7, 0), kHeatPositiveEnd);
}

TEST(HeatmapColors, PrimMismatchWithTinyDepthDifferenceIsCyan) {
  auto [a, b] = row_of({{1, 5.0f, 2, 5.0005f}, {1, 5.0f, 1, 6.0f}});  // scale 1: threshold 1e-3
  Image8 h = depth_heatmap(a, b);
  EXPECT_EQ(h.get(0, 0), kHeatPrimMismatch);
}

TEST(HeatmapColors, ExplicitScaleSaturates) {
  auto [a, b] = row_of({{1, 5.5f, 1, 5.0f}, {1, 5.0f, 1, 9.0f}});
  Image8 h = depth_heatmap(a, b, 0.5);
  EXPECT_EQ(h.get(0, 0), kHeatPositiveEnd);
  EXPECT_EQ(h.get(1, 0), kHeatNegativeEnd);
}

TEST(HeatmapColors, DepthImagesUseInfAsMiss) {
  DepthImage a{3, 1, {1.0f, kInf, kInf}}, b{3, 1, {1.0f, 2.0f, kInf}};
  Image8 h = depth_heatmap(a, b);
  EXPECT_EQ(h.get(0, 0), kHeatEqual);
  EXPECT_EQ(h.get(1, 0), kHeatOnlyB);
  EXPECT_EQ(h.get(2, 0), kHeatMissBoth);
  EXPECT_THROW(depth_heatmap(a, DepthImage{2, 1, {1, 1}}), InputError);
}

TEST(HeatmapScale, SymlogPositions) {
  EXPECT_EQ(heatmap_position(0, 1), 0);
  EXPECT_EQ(heatmap_position(1, 1), 1);
  EXPECT_EQ(heatmap_position(-3, 1), -1);
  EXPECT_NEAR(heatmap_position(1e-3, 1), std::log10(2.0) / std::log10(1001.0), 1e-15);
  EXPECT_NEAR(heatmap_position(-0.1, 1), -std::log10(101.0) / std::log10(1001.0), 1e-15);
  EXPECT_EQ(heatmap_position(kInf, 1), 1);
  EXPECT_EQ(heatmap_position(std::nan(""), 1), 1);
  EXPECT_EQ(heatmap_position(0.5, 0), 1);  // no scale: any difference saturates
}

// Each step away from the centre moves further from grey, on both sides.
TEST(HeatmapScale, MapIsMonotonicFromGrey) {
  auto distance = [](glm::u8vec3 c) {
    glm::vec3 d = glm::vec3(c) - glm::vec3(kHeatEqual);
    return glm::dot(d, d);
  };
  for (double sign : {1.0, -1.0}) {
    float previous = 0;
    for (int i = 1; i <= 50; ++i) {
      float now = distance(diverging_color(sign * i / 50.0));
      EXPECT_GE(now, previous) << sign * i / 50.0;
      previous = now;
    }
  }
  glm::u8vec3 warm = diverging_color(0.5), cool = diverging_color(-0.5);
  EXPECT_GT(warm.r, warm.b);
  EXPECT_GT(cool.b, cool.r);
}

TEST(HeatmapScale, AutoScaleIgnoresPixelsSeeingTwoSurfaces) {
  auto [a, b] = row_of({{1, 5.0f, 1, 5.25f}, {1, 5.0f, 2, 9.0f}, {1, 5.0f, kNoPrim, kInf}});
  EXPECT_EQ(auto_heatmap_scale(a, b), 0.25);
  auto [c, d] = row_of({{1, 5.0f, 2, 9.0f}});  // nothing else differs: fall back to all pixels
  EXPECT_EQ(auto_heatmap_scale(c, d), 4.0);
  Image8 h = depth_heatmap(a, b);
  EXPECT_EQ(h.get(0, 0), kHeatNegativeEnd);  // the same-primitive difference sets the scale
  EXPECT_EQ(h.get(1, 0), kHeatNegativeEnd);  // the two-surface pixel saturates
}

TEST(HeatmapMarks, LonePixelsAreEnlargedOverNeutralPixelsOnly) {
  FrameBuffer a(7, 5), b(7, 5);
  for (size_t i = 0; i < a.prim.size(); ++i) {
    a.prim[i] = b.prim[i] = 1;
    a.depth[i] = b.depth[i] = 5.0f;
  }
  b.prim[a.index(3, 2)] = kNoPrim;  // hit in a only, in the middle
  b.depth[a.index(3, 2)] = kInf;
  b.depth[a.index(4, 2)] = 5.5f;  // a depth difference right beside it
  HeatmapOptions options;
  options.mark_radius = 1;
  Image8 marked = depth_diff_image(a, b, options);
  for (int y = 1; y <= 3; ++y)
    for (int x = 2; x <= 3; ++x) EXPECT_EQ(marked.get(x, y), kHeatOnlyA) << x << "," << y;
  EXPECT_EQ(marked.get(4, 2), kHeatNegativeEnd);  // a nearer: depth colour kept
  EXPECT_EQ(marked.get(4, 1), kHeatOnlyA);
  EXPECT_EQ(marked.get(1, 2), kHeatEqual);
  EXPECT_EQ(marked.get(3, 0), kHeatEqual);
  options.mark_radius = 0;
  Image8 exact = depth_diff_image(a, b, options);
  EXPECT_EQ(exact.get(3, 2), kHeatOnlyA);
  EXPECT_EQ(exact.get(2, 2), kHeatEqual);
  Image8 plain = depth_heatmap(a, b);  // the plain map is never enlarged
  EXPECT_EQ(plain.get(2, 2), kHeatEqual);
}

TEST(HeatmapColorbar, AppendsAtTheRightAndKeepsThePixels) {
  auto [a, b] = row_of({{1, 5.0f, 1, 5.0f}, {1, 6.0f, 1, 5.0f}});
  Image8 h = depth_heatmap(a, b);
  Image8 full = with_colorbar(h, 1.0);
  EXPECT_GT(full.width, h.width + 40);
  EXPECT_GE(full.height, h.height);
  EXPECT_EQ(full.get(0, 0), h.get(0, 0));
  EXPECT_EQ(full.get(1, 0), h.get(1, 0));
  Image8 none = with_colorbar(h, 0.0);  // no difference at all: still a valid image
  EXPECT_GT(none.width, h.width);
}

TEST(ComposeSideBySide, PanelsWithLabelBands) {
  Image8 left(40, 30, {200, 0, 0}), right(50, 20, {0, 200, 0});
  Image8 out = side_by_side({{"left", left}, {"right", right}});
  int band = out.height - 30;
  EXPECT_GT(band, 10);
  EXPECT_GE(out.width, 40 + 50 + 4);
  EXPECT_EQ(out.get(0, band), glm::u8vec3(200, 0, 0));
  EXPECT_EQ(out.get(39, out.height - 1), glm::u8vec3(200, 0, 0));
  EXPECT_EQ(out.get(out.width - 1, band), glm::u8vec3(0, 200, 0));
  int white = 0;  // the labels are drawn in white in the band
  for (int y = 0; y < band; ++y)
    for (int x = 0; x < out.width; ++x) white += out.get(x, y) == glm::u8vec3(255);
  EXPECT_GT(white, 20);
}

}  // namespace
}  // namespace rastray
