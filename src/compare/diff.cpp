#include "compare/diff.h"

#include <algorithm>
#include <span>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <span>
#include <vector>

#include "common/util/errors.h"

namespace rastray {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require_same_size(int wa, int ha, int wb, int hb, const char* what) {
  if (wa != wb || ha != hb)
    throw InputError(std::string(what) + " differ in size: " + std::to_string(wa) + "x" + std::to_string(ha) + " vs " +
                     std::to_string(wb) + "x" + std::to_string(hb));
}

// Absolute and relative difference of two depths of a pixel hit in both inputs.
struct DepthDelta {
  double abs, rel;
};

DepthDelta depth_delta(float da, float db) {
  if (da == db) return {0.0, 0.0};
  if (!std::isfinite(da) || !std::isfinite(db)) return {kInf, kInf};  // a renderer bug: loud, not NaN
  double abs = std::fabs(double(da) - double(db));
  double scale = std::max(std::fabs(double(da)), std::fabs(double(db)));  // > 0 since da != db
  return {abs, abs / scale};
}

// Mean, RMS, max and exact p99 (nearest rank: the ceil(0.99 n)-th smallest) of |da - db|.
void depth_statistics(DiffReport& report, std::vector<double>& abs_diffs, double rel_sum, double rel_max) {
  size_t n = abs_diffs.size();
  report.depth_compared = n;
  if (n == 0) return;
  double sum = 0, sum_sq = 0, max = 0;
  for (double d : abs_diffs) {
    sum += d;
    sum_sq += d * d;
    max = std::max(max, d);
  }
  report.depth_abs.mean = sum / double(n);
  report.depth_abs.rms = std::sqrt(sum_sq / double(n));
  report.depth_abs.max = max;
  size_t rank = size_t(std::ceil(0.99 * double(n)));  // 1-based nearest rank, 1 <= rank <= n
  std::nth_element(abs_diffs.begin(), abs_diffs.begin() + (rank - 1), abs_diffs.end());
  report.depth_abs.p99 = abs_diffs[rank - 1];
  report.depth_rel.mean = rel_sum / double(n);
  report.depth_rel.max = rel_max;
}

// One side of a coverage comparison: hit(i) says whether pixel i is covered; its depths, and its primitive ids
// (null when unknown).
template <class Hit>
struct CoverageSide {
  Hit hit;
  std::span<const float> depth;
  const uint32_t* prim;
};
template <class Hit>
CoverageSide(Hit, std::span<const float>, const uint32_t*) -> CoverageSide<Hit>;

// Coverage, primitive-id and depth fields of sides a and b over n pixels.
template <class HitA, class HitB>
void compare_coverage(DiffReport& report, size_t n, const CoverageSide<HitA>& a, const CoverageSide<HitB>& b) {
  std::span<const float> depth_a = a.depth;
  std::span<const float> depth_b = b.depth;
  const uint32_t* prim_a = a.prim;
  const uint32_t* prim_b = b.prim;
  std::vector<double> abs_diffs;
  double rel_sum = 0, rel_max = 0;
  for (size_t i = 0; i < n; ++i) {
    bool ha = a.hit(i), hb = b.hit(i);
    report.covered_a += ha;
    report.covered_b += hb;
    if (ha != hb) ++report.coverage_mismatch;
    if (!(ha && hb)) continue;
    if (prim_a && prim_b && prim_a[i] != prim_b[i]) ++report.prim_mismatch;
    DepthDelta d = depth_delta(depth_a[i], depth_b[i]);
    abs_diffs.push_back(d.abs);
    rel_sum += d.rel;
    rel_max = std::max(rel_max, d.rel);
  }
  depth_statistics(report, abs_diffs, rel_sum, rel_max);
}

// Max channel difference and PSNR (peak 255, MSE over all channels) of two sRGB images.
void compare_colors(DiffReport& report, const Image8& a, const Image8& b) {
  int max = 0;
  double sum_sq = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    int d = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
    max = std::max(max, d);
    sum_sq += double(d) * d;
  }
  report.color.max = max;
  double mse = a.rgb.empty() ? 0.0 : sum_sq / double(a.rgb.size());
  report.color.psnr = mse == 0.0 ? kInf : 10.0 * std::log10(255.0 * 255.0 / mse);
}

nlohmann::json number(double v) {
  if (std::isnan(v)) return nullptr;  // not produced by diff(); kept so the JSON stays valid
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

}  // namespace

DiffReport diff(const FrameBuffer& a, const FrameBuffer& b) {
  require_same_size(a.width, a.height, b.width, b.height, "framebuffers");
  DiffReport report;
  report.pixels = uint64_t(a.width) * a.height;
  compare_coverage(report, report.pixels, CoverageSide{[&](size_t i) { return a.covered(i); }, a.depth, a.prim.data()},
                   CoverageSide{[&](size_t i) { return b.covered(i); }, b.depth, b.prim.data()});
  compare_colors(report, encode_srgb(a), encode_srgb(b));
  return report;
}

DiffReport diff(const Image8& a, const Image8& b, const DepthImage* depth_a, const DepthImage* depth_b) {
  require_same_size(a.width, a.height, b.width, b.height, "images");
  if (bool(depth_a) != bool(depth_b)) throw InputError("depth given for only one of the two images");
  DiffReport report;
  report.pixels = uint64_t(a.width) * a.height;
  report.prim_known = false;
  report.coverage_known = depth_a != nullptr;
  if (depth_a) {
    require_same_size(a.width, a.height, depth_a->width, depth_a->height, "first image and its depth");
    require_same_size(b.width, b.height, depth_b->width, depth_b->height, "second image and its depth");
    auto hit = [](const DepthImage& d) { return [&d](size_t i) { return std::isfinite(d.depth[i]); }; };
    const uint32_t* no_prims = nullptr;
    compare_coverage(report, report.pixels, CoverageSide{hit(*depth_a), depth_a->depth, no_prims},
                     CoverageSide{hit(*depth_b), depth_b->depth, no_prims});
  }
  compare_colors(report, a, b);
  return report;
}

nlohmann::json to_json(const DiffReport& r) {
  return {
      {"pixels", r.pixels},
      {"covered_a", r.covered_a},
      {"covered_b", r.covered_b},
      {"coverage_known", r.coverage_known},
      {"prim_known", r.prim_known},
      {"coverage_mismatch", r.coverage_mismatch},
      {"prim_mismatch", r.prim_mismatch},
      {"depth_abs",
       {{"mean", number(r.depth_abs.mean)},
        {"rms", number(r.depth_abs.rms)},
        {"max", number(r.depth_abs.max)},
        {"p99", number(r.depth_abs.p99)}}},
      {"depth_rel", {{"mean", number(r.depth_rel.mean)}, {"max", number(r.depth_rel.max)}}},
      {"color", {{"max", number(r.color.max)}, {"psnr", number(r.color.psnr)}}},
  };
}

}  // namespace rastray
