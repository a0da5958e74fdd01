#include "common/image/compose.h"

#include <algorithm>

#include "common/image/font.h"

namespace rastray {

namespace {
constexpr glm::u8vec3 kBand{24, 24, 24};
constexpr glm::u8vec3 kGap{64, 64, 64};  // lighter than the band and than a heatmap's background, so edges show
constexpr glm::u8vec3 kLabel{255, 255, 255};
}  // namespace

Image8 side_by_side(const std::vector<std::pair<std::string, Image8>>& panels) {
  int max_h = 0, total_w = 0;
  for (const auto& [label, image] : panels) {
    max_h = std::max(max_h, image.height);
    total_w += image.width;
  }
  int fs = std::max(1, (max_h + 100) / 250);  // 768 rows: font scale 3, about 30 px tall
  int pad = 4 * fs, gap = std::max(4, max_h / 100);
  int band_h = text_height("Ag", fs) + 2 * pad;
  total_w += gap * std::max(0, int(panels.size()) - 1);
  Image8 out(std::max(1, total_w), band_h + std::max(1, max_h), kGap);
  int x = 0;
  for (const auto& [label, image] : panels) {
    int label_fs = fs;  // shrink the label until it fits above its panel
    while (label_fs > 1 && text_width(label, label_fs) + 2 * pad > image.width) --label_fs;
    Image8 band(image.width, band_h, kBand);  // drawn apart so a long label is clipped to its panel
    draw_text(band, pad, (band_h - text_height("Ag", label_fs)) / 2, label, kLabel, label_fs);
    out.blit(band, x, 0);
    out.blit(image, x, band_h);
    x += image.width + gap;
  }
  return out;
}

}  // namespace rastray
