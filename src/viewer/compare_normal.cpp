// The side-by-side tab's normal layout: the three panels in a row at 1:1 (or the chosen zoom), each with its
// label above and its figures below (all of them), and under the row the stepping controls and the full
// probe readout of both sides.
#include <imgui.h>
#include <algorithm>
#include <cmath>

#include "compare/mismatch_words.h"
#include "renderers/loop_cursors.h"
#include "viewer/compare_colours.h"
#include "viewer/compare_tab.h"
#include "viewer/gui.h"
#include "viewer/panel_labels.h"
#include "viewer/probe_view.h"
#include "viewer/referee_view.h"
#include "viewer/step_controls.h"

namespace rastray::viewer {

namespace {
ImTextureID texture_id(GLuint texture) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)); }
}  // namespace

void CompareTab::draw_panels(const Gui& gui) {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  ImVec2 avail = ImGui::GetContentRegionAvail();
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  // The labels over the panels: as high as the longest one needs at the column's width.
  std::array<PanelLabel, 3> labels;
  for (int panel = 0; panel < 3; ++panel) labels[size_t(panel)] = panel_label(panel);
  const float column = std::floor((avail.x - 2 * gap) / 3 - 2);
  label_needed_ = 0;
  for (const PanelLabel& l : labels) label_needed_ = std::max(label_needed_, panel_label_height(l, column));
  // Room below the panels for their numbers, the key, the stepping controls and the probe; at least half
  // the height stays for the panels themselves, whatever the UI scale.
  const float below = std::min(line * 17, avail.y * 0.5f);
  label_height_ = std::max(3 * line, label_needed_);
  std::shared_ptr<const Scene> scene = scene_.render_scene(frame_size().x, frame_size().y);
  int w = panels_[0]->width() ? panels_[0]->width() : (scene ? scene->camera.width : 320);
  int h = panels_[0]->height() ? panels_[0]->height() : (scene ? scene->camera.height : 240);
  float scale = panel_scale(avail.x, avail.y - label_height_ - below, w, h);
  bool smooth = scale < 1;
  for (auto& p : panels_) p->set_smooth(smooth);
  diff_.set_smooth(smooth);
  // Each panel's column: its image, or a third of the width if that is wider (room for the words).
  const float width = std::max(std::round(w * scale), column);

  hover_.reset();
  // A table of three fixed columns: whatever does not fit a column is clipped, never pushing the next one.
  if (!ImGui::BeginTable("panel columns", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoPadOuterX)) return;
  for (int panel = 0; panel < 3; ++panel) ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthFixed, width);
  for (int panel = 0; panel < 3; ++panel) {
    ImGui::TableNextColumn();
    ImGui::PushID(panel);
    const char* names[] = {"##left", "##right", "##diff"};
    draw_panel_label(labels[size_t(panel)], width, label_height_);
    GLuint texture = panel < 2 ? panels_[panel]->texture() : diff_.texture();
    int tw = panel < 2 ? panels_[panel]->width() : diff_.width();
    int th = panel < 2 ? panels_[panel]->height() : diff_.height();
    bool shown = texture && tw == w && th == h;
    PanelInput in = image_panel(names[panel], shown ? texture_id(texture) : ImTextureID{}, w, h, scale, rects_[panel]);
    boxes_[panel] = rects_[panel];
    handle_input(in, rects_[panel]);
    draw_overlays(panel);
    draw_panel_numbers(panel, gui, width);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

void CompareTab::draw_below_panels(ImFont* mono) {
  ImGui::Separator();
  if (stepping_) {
    StepControlsOutcome out = draw_step_controls(*stepping_, play_);
    if (out.leave)
      stop_stepping();
    else if (out.restart)
      start_stepping(0);
  } else {
    bool can_step = has_cursor(settings_.left) || has_cursor(settings_.right);
    ImGui::BeginDisabled(!can_step);
    if (ImGui::Button("Step through the loops")) start_stepping(0);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped(can_step ? "watch each loop test one triangle or pixel at a time"
                                : "(the GL reference cannot be stepped: its loop runs inside Mesa)");
    ImGui::PopStyleColor();
  }
  ImGui::Separator();
  if (!probes_[0] && !probes_[1]) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("Probe: hover a pixel of any panel to see what both loops computed there; click to pin it.");
    ImGui::PopStyleColor();
    return;
  }
  ImGui::Text("Probe (%s): %s", pinned_ ? "pinned" : "hover",
              pinned_ ? "click the pixel again to unpin" : "click to pin");
  draw_referee_probe();
  if (ImGui::BeginTable("probe", 2, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_BordersInnerV)) {
    for (int side = 0; side < 2; ++side) {
      ImGui::TableNextColumn();
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(side_colour(side)));
      ImGui::TextUnformatted(side == 0 ? "LEFT" : "RIGHT");
      ImGui::PopStyleColor();
      if (probes_[side]) draw_probe(*probes_[side], probe_scenes_[side].get(), mono);
      draw_facts(structure_facts(side), ImGui::GetContentRegionAvail().x, mono);
    }
    ImGui::EndTable();
  }
}

// Who is right at the probed pixel, when the "who is right" mode has judged the frames shown.
void CompareTab::draw_referee_probe() const {
  const RefereeResult* judged = diff_.referee();
  if (!judged || !probed_pixel_) return;
  const FrameBuffer& f = *judged->left;
  const glm::ivec2 p = *probed_pixel_;
  if (p.x < 0 || p.y < 0 || p.x >= f.width || p.y >= f.height) return;
  const size_t i = f.index(p.x, p.y);
  MismatchClass c = judged->report.pixel[i];
  ImGui::SameLine();
  if (c == MismatchClass::None) {
    ImGui::TextDisabled("   referee: the two agree here");
    return;
  }
  glm::u8vec3 col = mismatch_color(c);
  ImGui::TextColored(ImVec4(col.r / 255.0f, col.g / 255.0f, col.b / 255.0f, 1), "   referee: %s, %s",
                     class_words(c).c_str(),
                     verdict_words(judged->report.verdict[i], settings_.left, settings_.right).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("(%s)", mismatch_explanation(c));  // what the class means, in a line
}

}  // namespace rastray::viewer
