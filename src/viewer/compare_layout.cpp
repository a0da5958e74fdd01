// The side-by-side tab's panels: the scale a frame is drawn at (fit, fill, 1:1, 2:1), the projector layout's
// frame shaped like its panel, and the words around a panel (its side's own settings, its numbers).
#include <imgui.h>
#include <algorithm>
#include <cmath>

#include "common/image/cost_image.h"
#include "common/shading/option_settings.h"
#include "viewer/colour_bar.h"
#include "viewer/compare_tab.h"
#include "viewer/panel_labels.h"

namespace rastray::viewer {

void CompareTab::set_present(bool on) {
  if (present_ == on) return;
  present_ = on;
  if (!on && present_size_.x > 0) {
    present_size_ = glm::ivec2(0);
    rerender();
    if (stepping_) start_stepping(uint64_t(std::max<int64_t>(preset_outer_steps_, 0)));
  }
}

void CompareTab::fit_present_size(float panel_w, float panel_h) {
  const Scene* base = scene_.base();
  if (!base || panel_w < 16 || panel_h < 16) return;
  // As many pixels as the chosen size (or the scene's) has, in the panel's shape.
  const double chosen = settings_.width > 0 ? double(settings_.width) * settings_.height
                                            : double(base->camera.width) * base->camera.height;
  const double aspect = double(panel_w) / panel_h;
  glm::ivec2 size(int(std::lround(std::sqrt(chosen * aspect))), 0);
  size.y = std::max(1, int(std::lround(size.x / aspect)));
  size.x = std::max(1, size.x);
  // Kept while within 3 % (a resize by a few pixels does not re-render).
  const glm::ivec2 now = present_size_;
  if (now.x > 0 && std::abs(size.x - now.x) <= now.x * 0.03 && std::abs(size.y - now.y) <= now.y * 0.03) return;
  if (pinned_ && now.x > 0) *pinned_ = glm::ivec2(glm::dvec2(*pinned_) * glm::dvec2(size) / glm::dvec2(now));
  if (pinned_ && now.x == 0) {
    glm::ivec2 from = settings_.width > 0 ? glm::ivec2(settings_.width, settings_.height)
                                          : glm::ivec2(base->camera.width, base->camera.height);
    *pinned_ = glm::ivec2(glm::dvec2(*pinned_) * glm::dvec2(size) / glm::dvec2(from));
  }
  present_size_ = size;
  rerender();
  if (stepping_) start_stepping(uint64_t(std::max<int64_t>(preset_outer_steps_, 0)));
}

float CompareTab::panel_scale(float avail_w, float avail_h, int w, int h) const {
  if (present_) {
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    return std::max(0.1f, std::min((avail_w - 2 * gap - 2) / (3.0f * w), avail_h / float(h)));  // fill, both ways
  }
  if (settings_.zoom == PanelZoom::Actual) return 1;
  if (settings_.zoom == PanelZoom::Double) return 2;
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  float fit = std::min((avail_w - 2 * gap - 2) / (3.0f * w), avail_h / float(h));
  // Shrink to fit; Fill also enlarges, by whole factors only, so each frame pixel stays a square block.
  if (settings_.zoom == PanelZoom::Fill && fit >= 2) return std::floor(fit);
  return std::clamp(fit, 0.1f, 1.0f);
}

// What this side alone was set to, of the options its loop uses.
std::string CompareTab::side_words(int side) const {
  const std::string& renderer = side == 0 ? settings_.left : settings_.right;
  const bool rays = renderer != "raster" && renderer != "gl";  // raster-naive tests rays per pixel
  return settings_words(settings_.options[size_t(side)], settings_.options[size_t(1 - side)], rays);
}

// Under a panel: a loop's counters, stage times and cost key, or the diff's key and figures.
void CompareTab::draw_panel_numbers(int panel, ImFont* mono, float width) {
  if (panel < 2) {
    draw_loop_stats(*panels_[panel], mono, width);
    if (panels_[panel]->show_mode() == ShowMode::Cost) {
      const FrameBuffer* f = panels_[panel]->frame();
      draw_cost_key(f && f->cost.recorded() ? total_cost_words(f->cost) : "", panels_[panel]->cost_max(), width);
    }
  } else {
    // The same renderer on both sides: the keys say which side, not the renderer twice.
    const bool same = settings_.left == settings_.right;
    ColourBarLabels names_ab{same ? "left" : settings_.left, same ? "right" : settings_.right};
    draw_diff_stats(diff_, settings_.diff, names_ab, mono, width);
  }
}

}  // namespace rastray::viewer
