// The diff report: hand-computed statistics on tiny framebuffers and images.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/util/errors.h"
#include "compare/diff.h"

namespace rastray {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// An ASCII micro-framebuffer: '.' is a miss, a digit d is a hit on primitive d at depth 10 + d.
FrameBuffer from_ascii(int w, int h, const std::string& rows) {
  FrameBuffer fb(w, h, glm::vec3(0.1f));
  std::string cells;
  for (char c : rows)
    if (c != ' ') cells += c;
  EXPECT_EQ(cells.size(), size_t(w) * h);
  for (size_t i = 0; i < cells.size(); ++i)
    if (cells[i] != '.') {
      fb.prim[i] = uint32_t(cells[i] - '0');
      fb.depth[i] = 10.0f + float(cells[i] - '0');
      fb.color[i] = glm::vec3(0.5f);
    }
  return fb;
}

TEST(DiffFrameBuffer, IdenticalIsAllZeroAndPsnrInf) {
  FrameBuffer a = from_ascii(4, 3, "..1. .12. 3333");
  DiffReport r = diff(a, a);
  EXPECT_EQ(r.pixels, 12u);
  EXPECT_EQ(r.covered_a, 7u);
  EXPECT_EQ(r.covered_b, 7u);
  EXPECT_EQ(r.coverage_mismatch, 0u);
  EXPECT_EQ(r.prim_mismatch, 0u);
  EXPECT_EQ(r.depth_abs.mean, 0);
  EXPECT_EQ(r.depth_abs.rms, 0);
  EXPECT_EQ(r.depth_abs.max, 0);
  EXPECT_EQ(r.depth_abs.p99, 0);
  EXPECT_EQ(r.depth_rel.mean, 0);
  EXPECT_EQ(r.depth_rel.max, 0);
  EXPECT_EQ(r.color.max, 0);
  EXPECT_TRUE(std::isinf(r.color.psnr) && r.color.psnr > 0);
  nlohmann::json j = to_json(r);
  EXPECT_EQ(j["color"]["psnr"], "inf");
  EXPECT_EQ(j["depth_abs"]["p99"], 0.0);
  EXPECT_EQ(j["coverage_known"], true);
}

TEST(DiffFrameBuffer, CoverageAndPrimMismatchCounts) {
  FrameBuffer a = from_ascii(4, 3, "..1. .12. 3333");
  FrameBuffer b = from_ascii(4, 3, ".11. ..2. 3343");
  // (1,0): b only; (1,1): a only; (3,2) prim 3 vs 4 -> 2 coverage mismatches, 1 prim mismatch.
  DiffReport r = diff(a, b);
  EXPECT_EQ(r.covered_a, 7u);
  EXPECT_EQ(r.covered_b, 7u);
  EXPECT_EQ(r.coverage_mismatch, 2u);
  EXPECT_EQ(r.prim_mismatch, 1u);
  EXPECT_EQ(r.depth_compared, 6u);
  // The one differing depth is 13 vs 14 among 6 compared pixels.
  EXPECT_DOUBLE_EQ(r.depth_abs.mean, 1.0 / 6);
  EXPECT_DOUBLE_EQ(r.depth_abs.max, 1.0);
  EXPECT_DOUBLE_EQ(r.depth_rel.max, 1.0 / 14);
  EXPECT_DOUBLE_EQ(r.depth_rel.mean, 1.0 / 14 / 6);
  // Colour: the b-only and a-only pixels are 0.5 vs 0.1 linear -> sRGB 188 vs 89.
  EXPECT_EQ(r.color.max, 188 - 89);
}

TEST(DiffFrameBuffer, OneChangedDepthGivesKnownStatistics) {
  FrameBuffer a(10, 10), b(10, 10);
  for (size_t i = 0; i < 100; ++i) {
    a.prim[i] = b.prim[i] = 0;
    a.depth[i] = b.depth[i] = 4.0f;
  }
  b.depth[37] = 6.0f;  // |d| = 2 at one of 100 pixels
  DiffReport r = diff(a, b);
  EXPECT_DOUBLE_EQ(r.depth_abs.mean, 2.0 / 100);
  EXPECT_DOUBLE_EQ(r.depth_abs.rms, std::sqrt(4.0 / 100));  // 0.2
  EXPECT_DOUBLE_EQ(r.depth_abs.max, 2.0);
  EXPECT_EQ(r.depth_abs.p99, 0.0);  // nearest rank: the 99th smallest of 100 is still 0
  EXPECT_DOUBLE_EQ(r.depth_rel.max, 2.0 / 6);
  EXPECT_DOUBLE_EQ(r.depth_rel.mean, 2.0 / 6 / 100);

  b.depth[38] = 3.0f;  // now two differences, 2 and 1: the 99th smallest is 1
  r = diff(a, b);
  EXPECT_DOUBLE_EQ(r.depth_abs.p99, 1.0);
  EXPECT_DOUBLE_EQ(r.depth_abs.mean, 3.0 / 100);
  EXPECT_DOUBLE_EQ(r.depth_abs.rms, std::sqrt(5.0 / 100));
}

TEST(DiffFrameBuffer, PsnrOfKnownError) {
  FrameBuffer a(2, 1, glm::vec3(0)), b(2, 1, glm::vec3(0));
  b.color[0] = glm::vec3(1, 0, 0);  // one channel of six off by 255: MSE = 255^2 / 6
  DiffReport r = diff(a, b);
  EXPECT_EQ(r.color.max, 255);
  EXPECT_NEAR(r.color.psnr, 10 * std::log10(6.0), 1e-12);
}

TEST(DiffFrameBuffer, NothingCoveredByBothGivesZeroDepthStats) {
  FrameBuffer a = from_ascii(2, 1, "1."), b = from_ascii(2, 1, ".1");
  DiffReport r = diff(a, b);
  EXPECT_EQ(r.coverage_mismatch, 2u);
  EXPECT_EQ(r.depth_compared, 0u);
  std::string dumped = to_json(r).dump();
  EXPECT_EQ(dumped.find("nan"), std::string::npos) << dumped;
  EXPECT_EQ(dumped.find("null"), std::string::npos) << dumped;
  EXPECT_EQ(r.depth_abs.mean, 0);
  EXPECT_EQ(r.depth_rel.mean, 0);
}

TEST(DiffFrameBuffer, NonFiniteDepthOnAHitIsInfiniteNotNan) {
  FrameBuffer a = from_ascii(2, 1, "11"), b = from_ascii(2, 1, "11");
  a.depth[0] = kInf;  // a renderer bug: hit, but no depth
  a.depth[1] = std::numeric_limits<float>::quiet_NaN();
  DiffReport r = diff(a, b);
  EXPECT_TRUE(std::isinf(r.depth_abs.max));
  EXPECT_TRUE(std::isinf(r.depth_rel.mean));
  nlohmann::json j = to_json(r);
  EXPECT_EQ(j["depth_abs"]["max"], "inf");
  EXPECT_EQ(j["depth_abs"]["rms"], "inf");
}

TEST(DiffFrameBuffer, SizeMismatchIsInputError) {
  EXPECT_THROW(diff(FrameBuffer(2, 2), FrameBuffer(2, 3)), InputError);
}

TEST(DiffFrameBuffer, JsonHasExactlyTheDocumentedFields) {
  nlohmann::json j = to_json(diff(from_ascii(2, 1, "1."), from_ascii(2, 1, "2.")));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"color", "coverage_known", "coverage_mismatch", "covered_a", "covered_b",
                                            "depth_abs", "depth_rel", "pixels", "prim_known", "prim_mismatch"}));
  EXPECT_EQ(j["depth_abs"].size(), 4u);
  EXPECT_TRUE(j["depth_abs"].contains("p99"));
  EXPECT_EQ(j["depth_rel"].size(), 2u);
  EXPECT_EQ(j["color"].size(), 2u);
  EXPECT_EQ(j["prim_mismatch"], 1);
  EXPECT_DOUBLE_EQ(j["depth_abs"]["max"].get<double>(), 1.0);
}

TEST(DiffImages, WithoutDepthCoverageUnknown) {
  Image8 a(3, 1, {10, 20, 30}), b = a;
  b.rgb[4] = 25;  // one channel off by 5
  DiffReport r = diff(a, b);
  EXPECT_FALSE(r.coverage_known);
  EXPECT_FALSE(r.prim_known);
  EXPECT_EQ(r.coverage_mismatch, 0u);
  EXPECT_EQ(r.covered_a, 0u);
  EXPECT_EQ(r.color.max, 5);
  EXPECT_NEAR(r.color.psnr, 10 * std::log10(255.0 * 255.0 / (25.0 / 9)), 1e-12);
  EXPECT_EQ(to_json(r)["coverage_known"], false);
}

TEST(DiffImages, DepthGivesCoverage) {
  Image8 a(3, 1), b(3, 1);
  DepthImage da{3, 1, {1.0f, kInf, 2.0f}}, db{3, 1, {1.5f, 3.0f, 2.0f}};
  DiffReport r = diff(a, b, &da, &db);
  EXPECT_TRUE(r.coverage_known);
  EXPECT_FALSE(r.prim_known);
  EXPECT_EQ(r.covered_a, 2u);
  EXPECT_EQ(r.covered_b, 3u);
  EXPECT_EQ(r.coverage_mismatch, 1u);
  EXPECT_DOUBLE_EQ(r.depth_abs.mean, 0.25);
  EXPECT_DOUBLE_EQ(r.depth_abs.max, 0.5);
  EXPECT_DOUBLE_EQ(r.depth_rel.max, 0.5 / 1.5);
}

TEST(DiffImages, BadInputs) {
  Image8 a(3, 1), b(3, 2);
  EXPECT_THROW(diff(a, b), InputError);
  DepthImage d{3, 1, std::vector<float>(3, 1.0f)}, wrong{2, 1, {1.0f, 1.0f}};
  EXPECT_THROW(diff(a, a, &d, nullptr), InputError);
  EXPECT_THROW(diff(a, a, &d, &wrong), InputError);
}

}  // namespace
}  // namespace rastray
