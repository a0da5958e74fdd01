// The side-by-side tab's words around its panels, in both layouts: the label over each panel, its figures
// and headline (panel_facts.h) from the frames shown, the scale a frame is drawn at in the normal layout.
#include <imgui.h>
#include <algorithm>
#include <cmath>

#include "common/shading/option_settings.h"
#include "renderers/registry.h"
#include "viewer/compare_tab.h"
#include "viewer/gui.h"
#include "viewer/panel_facts.h"
#include "viewer/panel_labels.h"

namespace rastray::viewer {

float CompareTab::panel_scale(float avail_w, float avail_h, int w, int h) const {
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

PanelLabel CompareTab::panel_label(int panel) const {
  PanelLabel l;
  if (panel == 2) {
    const std::string& left = stepping_ ? stepping_->renderer(0) : settings_.left;  // "your trace" too
    l = diff_label(settings_.diff.mode, left, settings_.right, diff_.referee_status());
  } else {
    const std::string& renderer = stepping_ ? stepping_->renderer(panel) : panels_[panel]->result().renderer;
    l = loop_label(panel, renderer, *panels_[panel], stepping_ != nullptr, side_words(panel));
  }
  if (present_ && l.progress < 0 && !l.error && !l.status.empty()) {
    l.title += "   " + l.status;  // the projector layout: the title and the status on one line (wrapped if need be)
    l.status.clear();
  }
  return l;
}

LoopFactsInput CompareTab::loop_input(int side) const {
  const LoopPanel& p = *panels_[side];
  LoopFactsInput in;
  in.side = side;
  in.renderer = stepping_ ? stepping_->renderer(side) : p.result().renderer;
  in.frame = p.frame();
  in.options = p.result().options;
  in.complete = p.complete();
  in.time_s = p.result().time_s;
  in.mean_time_s = p.mean_time_s();
  in.renders = p.renders();
  in.cost_view = p.show_mode() == ShowMode::Cost;
  in.cost_scale = p.cost_scale();
  in.cost_mean = p.cost_mean();
  in.cost_max = p.cost_max();
  return in;
}

DiffFactsInput CompareTab::diff_input() const {
  DiffFactsInput in;
  in.diff = &diff_;
  in.settings = settings_.diff;
  // The same renderer on both sides: the keys say which side, not the renderer twice.
  const std::string& left = stepping_ ? stepping_->renderer(0) : settings_.left;  // "your trace" too
  const bool same = left == settings_.right;
  in.names = {same ? "left" : left, same ? "right" : settings_.right};
  in.drawn = stepping_ ? diff_.drawn_count() : -1;
  return in;
}

FactList CompareTab::column_facts(int panel, bool with_probe) const {
  if (panel == 2) return diff_facts(diff_input());
  FactList out = stepping_ && stepping_->cursor(panel)
                     ? cursor_facts(panel, stepping_->cursor(panel), stepping_->scene().get())
                     : loop_facts(loop_input(panel));
  if (with_probe && probes_[panel]) {
    FactList probe = probe_facts(panel, *probes_[panel], probe_scenes_[panel].get(), pinned_.has_value());
    out.insert(out.end(), probe.begin(), probe.end());
  }
  if (with_probe) {
    FactList walk = structure_facts(panel);
    out.insert(out.end(), walk.begin(), walk.end());
  }
  return out;
}

Fact CompareTab::column_callout(int panel) const {
  if (panel == 2) return diff_callout(diff_input());
  if (stepping_ && stepping_->cursor(panel)) return cursor_callout(panel, stepping_->cursor(panel));
  return loop_callout(loop_input(panel));
}

// A headline figure in the call-out type, wrapped to the column; its tooltip says what it counts.
void CompareTab::draw_callout(const Fact& callout, ImFont* font, float width) const {
  if (font) ImGui::PushFont(font);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.93f, 0.6f, 1));
  ImGui::TextWrapped("%s", callout.text.c_str());
  ImGui::PopStyleColor();
  ImGui::PopTextWrapPos();
  if (font) ImGui::PopFont();
  if (!callout.tooltip.empty() && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s (%s)", callout.tooltip.c_str(), callout.unit.c_str());
}

// Under a panel in the normal layout: its headline and every one of its figures.
void CompareTab::draw_panel_numbers(int panel, const Gui& gui, float width) {
  callouts_[size_t(panel)] = column_callout(panel);
  draw_callout(callouts_[size_t(panel)], gui.callout_font(), width);
  shown_facts_[size_t(panel)] = column_facts(panel, false);
  shown_lines_[size_t(panel)].assign(shown_facts_[size_t(panel)].size(), true);
  draw_facts(shown_facts_[size_t(panel)], width, gui.mono_font());
}

std::string CompareTab::key_hint() const {
  if (!stepping_) return "";
  const RendererEntry* e = find_renderer(stepping_->renderer(0));
  std::string outer = e && !e->outer_unit.empty() ? std::string(e->outer_unit) : "outer steps";
  if (outer.ends_with('s')) outer.pop_back();  // "pixels" -> "pixel"
  return "space: play   →: next " + outer + "   ↓: next test   End: to the end";
}

}  // namespace rastray::viewer
