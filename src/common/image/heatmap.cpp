// Diverging map after K. Moreland, "Diverging Color Maps for Scientific Visualization" (2009):
// end colours of his cool-warm map, interpolated in CIELAB so equal steps look equal; the
// centre is mid grey instead of his light grey so that "equal" reads as neutral on screen.
#include "common/image/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include "common/image/font.h"
#include "common/util/errors.h"

namespace rastray {

namespace {

// ---------------------------------------------------------------- CIELAB (D65)

struct Lab {
  double L, a, b;
};

double lab_f(double t) {  // CIE 1976 companding, linear near zero
  constexpr double e = 6.0 / 29.0;
  return t > e * e * e ? std::cbrt(t) : t / (3 * e * e) + 4.0 / 29.0;
}

double lab_f_inverse(double f) {
  constexpr double e = 6.0 / 29.0;
  return f > e ? f * f * f : 3 * e * e * (f - 4.0 / 29.0);
}

constexpr double kWhiteX = 0.95047, kWhiteZ = 1.08883;

Lab to_lab(glm::u8vec3 c) {
  double r = srgb_decode(c.r), g = srgb_decode(c.g), b = srgb_decode(c.b);
  // linear sRGB -> XYZ (D65), then relative to the white point.
  double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / kWhiteX;
  double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / kWhiteZ;
  return {116 * lab_f(y) - 16, 500 * (lab_f(x) - lab_f(y)), 200 * (lab_f(y) - lab_f(z))};
}

glm::u8vec3 from_lab(const Lab& lab) {
  double fy = (lab.L + 16) / 116;
  double x = kWhiteX * lab_f_inverse(fy + lab.a / 500), y = lab_f_inverse(fy),
         z = kWhiteZ * lab_f_inverse(fy - lab.b / 200);
  // XYZ -> linear sRGB, then the sRGB transfer function (clamped).
  double r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
  double g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
  double b = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
  return {srgb_encode(float(r)), srgb_encode(float(g)), srgb_encode(float(b))};
}

// ---------------------------------------------------------------- pixel classification

// Two depth layers with optional primitive ids; a pixel is hit by its prim id, else by a finite depth.
struct DepthPair {
  int width, height;
  std::span<const float> depth_a;
  std::span<const float> depth_b;
  const uint32_t* prim_a = nullptr;
  const uint32_t* prim_b = nullptr;

  bool hit_a(size_t i) const { return prim_a ? prim_a[i] != kNoPrim : std::isfinite(depth_a[i]); }
  bool hit_b(size_t i) const { return prim_b ? prim_b[i] != kNoPrim : std::isfinite(depth_b[i]); }
  bool prim_differs(size_t i) const { return prim_a && prim_b && prim_a[i] != prim_b[i]; }
};

DepthPair pair_of(const FrameBuffer& a, const FrameBuffer& b) {
  if (a.width != b.width || a.height != b.height) throw InputError("heatmap: framebuffers differ in size");
  return {a.width, a.height, a.depth, b.depth, a.prim.data(), b.prim.data()};
}

DepthPair pair_of(const DepthImage& a, const DepthImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("heatmap: depth images differ in size: " + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
  return {a.width, a.height, a.depth, b.depth};
}

// The auto scale: the largest finite |a - b| over pixels hit in both by the same primitive, so
// that a silhouette pixel seeing two different surfaces does not flatten the rest of the map.
double auto_scale(const DepthPair& p) {
  double max_same = 0, max_any = 0;
  for (size_t i = 0; i < size_t(p.width) * p.height; ++i) {
    if (!p.hit_a(i) || !p.hit_b(i)) continue;
    double d = std::fabs(double(p.depth_a[i]) - double(p.depth_b[i]));
    if (!std::isfinite(d)) continue;
    max_any = std::max(max_any, d);
    if (!p.prim_differs(i)) max_same = std::max(max_same, d);
  }
  return max_same > 0 ? max_same : max_any;
}

// Loud pixels (coverage or primitive mismatch) are easy to miss when alone; paint their colour
// over the neutral pixels (equal grey, background) within `radius`, leaving depth colours alone.
void enlarge_marks(Image8& image, const std::vector<size_t>& loud, int radius) {
  Image8 exact = image;
  for (size_t i : loud) {
    int x = int(i % size_t(image.width)), y = int(i / size_t(image.width));
    glm::u8vec3 c = exact.get(x, y);
    for (int ny = std::max(0, y - radius); ny <= std::min(image.height - 1, y + radius); ++ny)
      for (int nx = std::max(0, x - radius); nx <= std::min(image.width - 1, x + radius); ++nx) {
        glm::u8vec3 n = exact.get(nx, ny);
        if (n == kHeatEqual || n == kHeatMissBoth) image.set(nx, ny, c);
      }
  }
}

Image8 heatmap_of(const DepthPair& p, double scale, int mark_radius) {
  if (!(scale > 0)) scale = auto_scale(p);
  double prim_threshold = scale * kHeatLinearFraction;
  Image8 image(p.width, p.height);
  std::vector<size_t> loud;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      size_t i = size_t(y) * p.width + x;
      bool ha = p.hit_a(i), hb = p.hit_b(i);
      glm::u8vec3 c;
      if (!ha && !hb)
        c = kHeatMissBoth;
      else if (!hb)
        c = kHeatOnlyA;
      else if (!ha)
        c = kHeatOnlyB;
      else {
        float da = p.depth_a[i], db = p.depth_b[i];
        double d = da == db ? 0.0 : double(da) - double(db);  // a non-finite d saturates the map
        bool near_equal = std::fabs(d) <= prim_threshold;
        c = p.prim_differs(i) && near_equal ? kHeatPrimMismatch : diverging_color(heatmap_position(d, scale));
      }
      if (ha != hb || (ha && p.prim_differs(i))) loud.push_back(i);
      image.set(x, y, c);
    }
  if (mark_radius > 0) enlarge_marks(image, loud, mark_radius);
  return image;
}

// ---------------------------------------------------------------- colour bar

constexpr glm::u8vec3 kPanelBackground{48, 48, 48};
constexpr glm::u8vec3 kText{255, 255, 255};
constexpr glm::u8vec3 kSwatchOutline{160, 160, 160};

std::string tick_label(double v) {
  if (v == 0) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.3g", v);
  return buf;
}

struct Tick {
  double t;  // position on the bar, -1 at the bottom, +1 at the top
  std::string label;
};

// Ticks in order of importance: the ends, zero, then each decade of the symlog scale.
std::vector<Tick> ticks_for(double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) return {{0.0, "0"}};
  std::vector<Tick> ticks = {{1, tick_label(scale)}, {-1, tick_label(-scale)}, {0, "0"}};
  for (double fraction : {1e-1, 1e-2, 1e-3})
    for (double sign : {1.0, -1.0})
      ticks.push_back({heatmap_position(sign * fraction * scale, scale), tick_label(sign * fraction * scale)});
  return ticks;
}

struct LegendEntry {
  glm::u8vec3 color;
  std::string label;
};

}  // namespace

double heatmap_position(double signed_diff, double scale) {
  if (signed_diff == 0) return 0;
  if (std::isnan(signed_diff) || !(scale > 0) || !std::isfinite(scale)) return 1;
  double d0 = scale * kHeatLinearFraction;
  // symlog: linear for |d| << d0, logarithmic above, 1 at |d| = scale.
  double t = std::log10(1 + std::fabs(signed_diff) / d0) / std::log10(1 + scale / d0);
  return std::copysign(std::min(t, 1.0), signed_diff);
}

glm::u8vec3 diverging_color(double t) {
  if (t == 0) return kHeatEqual;
  if (t >= 1) return kHeatPositiveEnd;
  if (t <= -1) return kHeatNegativeEnd;
  Lab from = to_lab(kHeatEqual), to = to_lab(t > 0 ? kHeatPositiveEnd : kHeatNegativeEnd);
  double s = std::fabs(t);
  return from_lab({from.L + s * (to.L - from.L), from.a + s * (to.a - from.a), from.b + s * (to.b - from.b)});
}

double auto_heatmap_scale(const FrameBuffer& a, const FrameBuffer& b) { return auto_scale(pair_of(a, b)); }
double auto_heatmap_scale(const DepthImage& a, const DepthImage& b) { return auto_scale(pair_of(a, b)); }

Image8 depth_heatmap(const FrameBuffer& a, const FrameBuffer& b, double scale) {
  return heatmap_of(pair_of(a, b), scale, 0);
}
Image8 depth_heatmap(const DepthImage& a, const DepthImage& b, double scale) {
  return heatmap_of(pair_of(a, b), scale, 0);
}

Image8 with_colorbar(const Image8& heatmap, double scale, const HeatmapOptions& options) {
  int fs = std::max(1, (heatmap.height + 100) / 250);  // font scale grows with the image, as in side_by_side
  int pad = 6 * fs, line = text_height("Ag", fs) + 3 * fs;
  // What the values are, in words with their unit: eye-space depth (distance along the view axis) in scene units.
  std::vector<std::string> title = {"depth difference", options.name_a + " - " + options.name_b,
                                    "eye depth, scene units",
                                    scale > 0 ? "log scale up to +-" + tick_label(scale).substr(1) : "no difference"};
  std::vector<LegendEntry> legend = {{kHeatEqual, "equal depth"},
                                     {kHeatOnlyA, "hit in " + options.name_a + " only"},
                                     {kHeatOnlyB, "hit in " + options.name_b + " only"},
                                     {kHeatPrimMismatch, "other primitive, same depth"},
                                     {kHeatMissBoth, "missed by both"}};
  std::vector<Tick> ticks = ticks_for(scale);
  if (ticks.size() > 2) {  // the bar's ends say which way: red, a farther; blue, a nearer
    ticks[0].label += " " + options.name_a + " farther";
    ticks[1].label += " " + options.name_a + " nearer";
  }

  // Column width: the widest of the title, the bar with its labels, and the legend.
  int bar_w = 10 * fs, tick_len = 4 * fs, swatch = text_height("A", fs);
  int content_w = 0;
  for (const auto& t : title) content_w = std::max(content_w, text_width(t, fs));
  for (const auto& t : ticks) content_w = std::max(content_w, bar_w + tick_len + pad / 2 + text_width(t.label, fs));
  for (const auto& e : legend) content_w = std::max(content_w, swatch + pad + text_width(e.label, fs));
  int column_w = content_w + 2 * pad;

  int title_h = int(title.size()) * line, legend_h = int(legend.size()) * line;
  int label_half = text_height("0", fs) / 2 + fs;
  int min_bar_h = 60 * fs;  // below this the image grows taller than the heatmap
  int height =
      std::max(heatmap.height, pad + title_h + pad + label_half + min_bar_h + label_half + pad + legend_h + pad);

  Image8 out(heatmap.width + column_w, height, kPanelBackground);
  out.blit(heatmap, 0, 0);
  int x0 = heatmap.width + pad, y = pad;
  for (const auto& t : title) {
    draw_text(out, x0, y, t, kText, fs);
    y += line;
  }

  // The bar: +scale at the top (a farther, red), -scale at the bottom (a nearer, blue).
  int bar_top = y + pad + label_half;
  int bar_h = height - pad - legend_h - pad - label_half - bar_top;
  for (int r = 0; r < bar_h; ++r) out.fill_rect(x0, bar_top + r, bar_w, 1, diverging_color(1 - 2 * (r + 0.5) / bar_h));
  std::vector<std::pair<int, int>> used;  // label rows already taken, to drop overlapping ticks
  for (const auto& t : ticks) {
    int ty = bar_top + int(std::lround((1 - t.t) / 2 * (bar_h - 1)));
    int label_top = ty - text_height("0", fs) / 2, label_bottom = label_top + text_height("0", fs);
    bool overlaps = std::any_of(used.begin(), used.end(),
                                [&](auto r) { return label_top < r.second + fs && label_bottom + fs > r.first; });
    if (overlaps) continue;
    used.push_back({label_top, label_bottom});
    out.fill_rect(x0 + bar_w, ty - fs / 2, tick_len, std::max(1, fs / 2 + 1), kText);
    draw_text(out, x0 + bar_w + tick_len + pad / 2, label_top, t.label, kText, fs);
  }

  // Legend of the special colours, each swatch outlined so the dark one shows.
  y = height - pad - legend_h;
  for (const auto& e : legend) {
    out.fill_rect(x0, y, swatch, swatch, kSwatchOutline);
    out.fill_rect(x0 + 1, y + 1, swatch - 2, swatch - 2, e.color);
    draw_text(out, x0 + swatch + pad, y, e.label, kText, fs);
    y += line;
  }
  return out;
}

namespace {
Image8 diff_image_of(const DepthPair& p, const HeatmapOptions& options) {
  double scale = options.scale > 0 ? options.scale : auto_scale(p);
  int radius = options.mark_radius >= 0 ? options.mark_radius : p.height / 384;  // 2 px at 768 rows
  return with_colorbar(heatmap_of(p, scale, radius), scale, options);
}
}  // namespace

Image8 depth_diff_image(const FrameBuffer& a, const FrameBuffer& b, const HeatmapOptions& options) {
  return diff_image_of(pair_of(a, b), options);
}

Image8 depth_diff_image(const DepthImage& a, const DepthImage& b, const HeatmapOptions& options) {
  return diff_image_of(pair_of(a, b), options);
}

}  // namespace rastray
