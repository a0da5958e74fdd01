#include "common/image/compose.h"

#include <algorithm>
#include <sstream>

#include "common/image/font.h"

namespace rastray {

namespace {
constexpr glm::u8vec3 kBand{24, 24, 24};
constexpr glm::u8vec3 kGap{64, 64, 64};  // lighter than the band and than a heatmap's background, so edges show
constexpr glm::u8vec3 kLabel{255, 255, 255};

// Greedy word wrap: as many words on a line as fit in `width` at `scale` (a lone long word keeps its line).
std::vector<std::string> wrap_words(const std::string& text, int width, int scale) {
  std::istringstream words(text);
  std::vector<std::string> lines;
  std::string word;
  while (words >> word) {
    if (!lines.empty() && text_width(lines.back() + " " + word, scale) <= width)
      lines.back() += " " + word;
    else
      lines.push_back(word);
  }
  if (lines.empty()) lines.push_back("");
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (size_t i = 0; i < lines.size(); ++i) s += (i ? "\n" : "") + lines[i];
  return s;
}
}  // namespace

SideBySideLayout side_by_side_layout(const std::vector<std::pair<std::string, glm::ivec2>>& panels,
                                     CaptionFit fit) {
  int max_h = 0;
  for (const auto& [label, size] : panels) max_h = std::max(max_h, size.y);
  const int fs = std::max(1, (max_h + 100) / 250);  // 768 rows: font scale 3, about 30 px tall
  const int pad = 4 * fs, gap = std::max(4, max_h / 100);
  SideBySideLayout out;
  // Each caption: the largest scale up to fs at which it fits on one line, else wrapped at scale 1.
  for (const auto& [label, size] : panels) {
    PanelPlace p;
    p.font_scale = fs;
    while (p.font_scale > 1 && text_width(label, p.font_scale) + 2 * pad > size.x) --p.font_scale;
    const bool fits = text_width(label, p.font_scale) + 2 * pad <= size.x;
    p.lines = fits || fit == CaptionFit::ClipToPanel ? std::vector<std::string>{label}
                                                     : wrap_words(label, size.x - 2 * pad, 1);
    for (const std::string& l : p.lines) p.text_width = std::max(p.text_width, text_width(l, p.font_scale));
    p.text_height = text_height(joined(p.lines), p.font_scale);
    p.column_width = fit == CaptionFit::Wrap ? std::max(size.x, p.text_width + 2 * pad) : size.x;
    // The band: as tall as the tallest caption; ClipToPanel keeps it at one line of the full scale.
    const int band_text = fit == CaptionFit::Wrap ? p.text_height : text_height("Ag", fs);
    out.band_height = std::max(out.band_height, band_text + 2 * pad);
    out.panels.push_back(p);
  }
  int x = 0;
  for (size_t i = 0; i < panels.size(); ++i) {
    PanelPlace& p = out.panels[i];
    p.column_x = x;
    p.image_x = x + (p.column_width - panels[i].second.x) / 2;
    p.image_y = out.band_height;
    p.text_x = x + pad;
    p.text_y = (out.band_height - p.text_height) / 2;
    x += p.column_width + (i + 1 < panels.size() ? gap : 0);
  }
  out.width = std::max(1, x);
  out.height = out.band_height + std::max(1, max_h);
  return out;
}

Image8 side_by_side(const std::vector<std::pair<std::string, Image8>>& panels, CaptionFit fit) {
  std::vector<std::pair<std::string, glm::ivec2>> sizes;
  for (const auto& [label, image] : panels) sizes.push_back({label, {image.width, image.height}});
  const SideBySideLayout layout = side_by_side_layout(sizes, fit);
  Image8 out(layout.width, layout.height, kGap);
  for (size_t i = 0; i < panels.size(); ++i) {
    const PanelPlace& p = layout.panels[i];
    Image8 band(p.column_width, layout.band_height, kBand);  // drawn apart so a clipped caption stays in its column
    draw_text(band, p.text_x - p.column_x, p.text_y, joined(p.lines), kLabel, p.font_scale);
    out.blit(band, p.column_x, 0);
    out.blit(panels[i].second, p.image_x, p.image_y);
  }
  return out;
}

}  // namespace rastray
