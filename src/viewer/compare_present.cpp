// The side-by-side tab's projector layout: three columns, one per panel, each from the top its label (the
// side, the loop, what the loop is), its picture, its headline figure in large type, and as many of its
// figures as fit the room left, the most telling first. The picture is the frame as rendered (the lesson's
// or the scene's size, whatever the window), scaled by the same factor in every panel with nearest-neighbour
// sampling and centred in a box at least half the window high; every column is a child window of its own
// size, so nothing is drawn outside it and nothing runs into the next.
#include <imgui.h>
#include <algorithm>
#include <cmath>

#include "viewer/compare_tab.h"
#include "viewer/gui.h"
#include "viewer/panel_facts.h"
#include "viewer/panel_labels.h"
#include "viewer/step_controls.h"

namespace rastray::viewer {

namespace {
constexpr float kMinPanelShare = 0.5f;  // of the window's area: the three pictures' boxes at least this much

ImTextureID texture_id(GLuint texture) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)); }

float callout_height(const Fact& callout, ImFont* font, float width) {
  if (font) ImGui::PushFont(font);
  float h = ImGui::CalcTextSize(callout.text.c_str(), nullptr, false, width).y;
  if (font) ImGui::PopFont();
  return h + ImGui::GetStyle().ItemSpacing.y;
}

float facts_height(const FactList& facts, float width, ImFont* mono) {
  float h = 0;
  for (const FactLine& l : facts) h += fact_line_height(l, width, mono);
  return h;
}

// A child window exactly `size`, without scrolling: what does not fit is not drawn at all (the fitting
// above sees to it), and the screenshot's check would see it overflow.
bool begin_cell(const char* id, ImVec2 size) {
  return ImGui::BeginChild(
      id, size, false,
      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground);
}
}  // namespace

void CompareTab::draw_present(const Gui& gui) {
  if (stepping_) handle_step_keys(*stepping_, play_);  // the controls are keys here (the menu bar names them)
  const ImVec2 origin = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const ImGuiStyle& style = ImGui::GetStyle();
  const float gap = style.ItemSpacing.x, vgap = style.ItemSpacing.y;
  const float column = std::floor((avail.x - 2 * gap) / 3);
  ImFont* mono = gui.mono_font();

  std::array<PanelLabel, 3> labels;
  label_needed_ = 0;
  for (int panel = 0; panel < 3; ++panel) {
    labels[size_t(panel)] = panel_label(panel);
    label_needed_ = std::max(label_needed_, panel_label_height(labels[size_t(panel)], column));
  }
  label_height_ = label_needed_;
  float callout_h = 0, facts_needed = 0;
  for (int panel = 0; panel < 3; ++panel) {
    callouts_[size_t(panel)] = column_callout(panel);
    shown_facts_[size_t(panel)] = column_facts(panel, true);
    callout_h = std::max(callout_h, callout_height(callouts_[size_t(panel)], gui.callout_font(), column));
    facts_needed = std::max(facts_needed, facts_height(shown_facts_[size_t(panel)], column, mono));
  }

  // The pictures: the frame as it is, one scale for all three, in a box at least half the window high that
  // grows into whatever the figures leave.
  // At least half the window's area for the three boxes.
  const ImVec2 window = ImGui::GetMainViewport()->Size;
  const float min_box = std::ceil(kMinPanelShare * window.x * window.y / (3 * column));
  const int w = std::max(1, panels_[0]->width()), h = std::max(1, panels_[0]->height());
  float box_h = std::max(min_box, avail.y - label_height_ - callout_h - facts_needed - 2 * vgap);
  box_h = std::min(box_h, std::max(min_box, std::floor(h * column / float(w))));  // no taller than the picture
  const float scale = std::max(0.05f, std::min(column / float(w), box_h / float(h)));
  const ImVec2 image(std::round(w * scale), std::round(h * scale));
  for (auto& p : panels_) p->set_smooth(scale < 1);
  diff_.set_smooth(scale < 1);
  const float facts_h = std::max(0.0f, avail.y - label_height_ - box_h - callout_h - 2 * vgap);

  hover_.reset();
  const char* names[] = {"##left", "##right", "##diff"};
  const char* cells[] = {"left column", "right column", "diff column"};
  for (int panel = 0; panel < 3; ++panel) {
    const float x = origin.x + panel * (column + gap);
    ImGui::SetCursorScreenPos(ImVec2(x, origin.y));
    ImGui::PushID(panel);
    if (begin_cell(cells[panel], ImVec2(column, avail.y))) {
      draw_panel_label(labels[size_t(panel)], column, label_height_);
      // The box, and the picture centred in it.
      const ImVec2 box_min(std::floor(x), std::floor(origin.y + label_height_ + vgap));
      boxes_[panel].min = box_min;
      boxes_[panel].image_width = int(column);
      boxes_[panel].image_height = int(box_h);
      boxes_[panel].scale = 1;
      ImGui::SetCursorScreenPos(
          ImVec2(box_min.x + std::floor((column - image.x) / 2), box_min.y + std::floor((box_h - image.y) / 2)));
      GLuint texture = panel < 2 ? panels_[panel]->texture() : diff_.texture();
      const int tw = panel < 2 ? panels_[panel]->width() : diff_.width();
      const int th = panel < 2 ? panels_[panel]->height() : diff_.height();
      const bool shown = texture && tw == w && th == h;
      PanelInput in =
          image_panel(names[panel], shown ? texture_id(texture) : ImTextureID{}, w, h, scale, rects_[panel]);
      handle_input(in, rects_[panel]);
      draw_overlays(panel);
      ImGui::SetCursorScreenPos(ImVec2(box_min.x, box_min.y + box_h + vgap));
      draw_callout(callouts_[size_t(panel)], gui.callout_font(), column);
      ImGui::SetCursorScreenPos(ImVec2(box_min.x, box_min.y + box_h + vgap + callout_h));
      shown_lines_[size_t(panel)] = fit_facts(shown_facts_[size_t(panel)], column, facts_h, mono);
      if (begin_cell("figures", ImVec2(column, std::max(1.0f, facts_h))))
        draw_facts(shown_facts_[size_t(panel)], column, mono, shown_lines_[size_t(panel)]);
      ImGui::EndChild();
    }
    ImGui::EndChild();
    ImGui::PopID();
  }
}

}  // namespace rastray::viewer
