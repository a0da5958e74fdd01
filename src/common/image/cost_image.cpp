#include "common/image/cost_image.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/image/font.h"

namespace rastray {

namespace {

constexpr glm::u8vec3 kBackground{48, 48, 48};
constexpr glm::u8vec3 kText{255, 255, 255};

// viridis at t = 0, 1/8, ..., 1 (matplotlib's _viridis_data, rounded to 8 bits).
constexpr glm::u8vec3 kViridis[9] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},   {44, 114, 142}, {33, 145, 140},
                                     {40, 174, 128}, {94, 201, 98},  {173, 220, 48},  {253, 231, 37}};

std::string count_label(double v) {
  if (v >= 1e6) return std::to_string(int(std::lround(v / 1e6))) + "M";
  if (v >= 1e4) return std::to_string(int(std::lround(v / 1e3))) + "k";
  return std::to_string(int(std::lround(v)));
}

}  // namespace

glm::u8vec3 viridis(double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * 8;
  const int i = std::min(7, int(t));
  const double f = t - i;
  glm::dvec3 a(kViridis[i]), b(kViridis[i + 1]);
  return glm::u8vec3(glm::round(a + (b - a) * f));
}

double cost_position(double v, double max) { return max > 0 ? std::log1p(v) / std::log1p(max) : 0; }

std::vector<uint32_t> total_cost(const CostMap& cost) {
  std::vector<uint32_t> total(size_t(cost.width) * cost.height, 0);
  for (const auto& kind : cost.per_pixel)
    if (kind.size() == total.size())
      for (size_t i = 0; i < total.size(); ++i) total[i] += kind[i];
  return total;
}

std::string total_cost_words(const CostMap& cost) {
  if (!cost.of(CostKind::EdgeTests).empty()) return "edge + depth tests";
  if (!cost.of(CostKind::PrimaryNodes).empty()) return "primitive tests + node visits";
  return "primitive tests";
}

Image8 cost_image(const std::vector<uint32_t>& total, int width, int height, uint32_t max,
                  const std::vector<std::string>& title) {
  Image8 map(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) map.set(x, y, viridis(cost_position(total[size_t(y) * width + x], max)));
  // The colour bar column: title lines, then the bar (max at the top, 0 at the bottom) with its ticks.
  const int fs = std::max(1, (height + 100) / 250), pad = 6 * fs, line = text_height("Ag", fs) + 3 * fs;
  const int bar_w = 10 * fs, tick_len = 4 * fs;
  std::vector<std::pair<double, std::string>> ticks = {{0, "0"}};
  for (double v = 1; v < max; v *= 10) ticks.push_back({v, count_label(v)});
  ticks.push_back({double(max), count_label(max)});
  int content_w = 0;
  for (const auto& t : title) content_w = std::max(content_w, text_width(t, fs));
  for (const auto& t : ticks) content_w = std::max(content_w, bar_w + tick_len + pad + text_width(t.second, fs));
  const int title_h = int(title.size()) * line, label_half = text_height("0", fs) / 2 + fs;
  const int out_h = std::max(height, pad + title_h + pad + 2 * label_half + 60 * fs + pad);
  Image8 out(width + content_w + 2 * pad, out_h, kBackground);
  out.blit(map, 0, 0);
  const int x0 = width + pad;
  int y = pad;
  for (const auto& t : title) {
    draw_text(out, x0, y, t, kText, fs);
    y += line;
  }
  const int bar_top = y + pad + label_half, bar_h = out_h - pad - label_half - bar_top;
  for (int r = 0; r < bar_h; ++r) out.fill_rect(x0, bar_top + r, bar_w, 1, viridis(1 - (r + 0.5) / bar_h));
  int last_label = -1000000;
  for (auto it = ticks.rbegin(); it != ticks.rend(); ++it) {  // top down, dropping labels that would overlap
    const int ty = bar_top + int(std::lround((1 - cost_position(it->first, max)) * (bar_h - 1)));
    const int label_top = ty - text_height("0", fs) / 2;
    if (label_top < last_label + text_height("0", fs) + fs) continue;
    last_label = label_top;
    out.fill_rect(x0 + bar_w, ty - fs / 2, tick_len, std::max(1, fs / 2 + 1), kText);
    draw_text(out, x0 + bar_w + tick_len + pad / 2, label_top, it->second, kText, fs);
  }
  return out;
}

CostFigures cost_figures(std::span<const uint32_t> counts) {
  CostFigures f;
  if (counts.empty()) return f;
  f.total = std::accumulate(counts.begin(), counts.end(), uint64_t(0));
  f.mean = double(f.total) / double(counts.size());
  f.max = *std::max_element(counts.begin(), counts.end());
  std::vector<uint32_t> sorted(counts.begin(), counts.end());
  const size_t k = std::min(sorted.size() - 1, size_t(std::ceil(0.99 * double(sorted.size()))) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
  f.p99 = sorted[k];
  return f;
}

}  // namespace rastray
