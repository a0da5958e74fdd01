// The side-by-side tab's panel sizes: the scale a frame is drawn at (fit, fill, 1:1, 2:1), and the projector
// layout's frame shaped like its panel.
#include <imgui.h>
#include <algorithm>
#include <cmath>

#include "viewer/compare_tab.h"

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

}  // namespace rastray::viewer
