#include "viewer/lab/lab_tab.h"

#include <imgui.h>
#include <imgui_internal.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "viewer/lab/lab_pages.h"
#include "viewer/viewer.h"

namespace rastray::viewer {

LabTab::LabTab() {
  pages_.push_back(make_interval_page());
  pages_.push_back(make_lineline_page());
  pages_.push_back(make_earcut_page());
  pages_.push_back(make_tritri2d_page());
  pages_.push_back(make_rayplane_page());
  pages_.push_back(make_raytri_page());
  pages_.push_back(make_raysphere_page());
  pages_.push_back(make_raybox_page());
  pages_.push_back(make_raytorus_page());
  pages_.push_back(make_planeplane_page());
  pages_.push_back(make_tritri3d_page());
  pages_.push_back(make_boxbox_page());
  pages_.push_back(make_spheresphere_page());
  pages_.push_back(make_tetra_page());
  pages_.push_back(make_polyhedron_page());
  pages_.push_back(make_concave_page());
  pages_.push_back(make_capsule_page());
  pages_.push_back(make_bounds_page());
  for (size_t i = 0; i < pages_.size(); ++i)  // the CLI checks names against the list: keep them one
    if (i >= kLabPages.size() || kLabPages[i] != pages_[i]->name())
      throw std::logic_error("lab page " + std::string(pages_[i]->name()) +
                             " is not in kLabPages (viewer.h) at its place");
  show(0, false);
}

LabTab::~LabTab() = default;

std::string LabTab::page_name(int i) const { return pages_[size_t(i)]->name(); }

void LabTab::show(int index, bool stiff) {
  current_ = index;
  LabPage& page = *pages_[size_t(index)];
  page.stiff_on = stiff;
  if (stiff)
    page.stiff();
  else
    page.reset();
  page.look(view_);
}

bool LabTab::select(const std::string& name, bool stiff) {
  for (size_t i = 0; i < pages_.size(); ++i)
    if (name == pages_[i]->name()) {
      show(int(i), stiff);
      return true;
    }
  return false;
}

void LabTab::set_handles(const std::vector<std::pair<std::string, std::vector<double>>>& handles) {
  handles_ = HandleOverrides{handles, {}, ""};
  handles_applied_ = false;
}

std::string LabTab::handle_problem() const {
  if (!handles_.problem.empty()) return handles_.problem;
  for (size_t i = 0; i < handles_.values.size(); ++i)
    if (i >= handles_.used.size() || !handles_.used[i]) {
      std::string names;
      for (const auto& [key, value] : last_.inputs().items()) names += (names.empty() ? "" : ", ") + key;
      return "the page " + std::string(pages_[size_t(current_)]->name()) + " has no handle \"" + handles_.values[i].first +
             "\" (it has " + names + ")";
    }
  return "";
}

nlohmann::json LabTab::describe() const {
  const LabPage& page = *pages_[size_t(current_)];
  return {{"page", page.name()},
          {"title", page.title()},
          {"preset", page.stiff_on ? "stiff" : "default"},
          {"numbers", last_.values()},
          {"inputs", last_.inputs()},
          {"view", {{"x", view_rect_[0]}, {"y", view_rect_[1]}, {"width", view_rect_[2]}, {"height", view_rect_[3]}}}};
}

void LabTab::draw(float ui_scale, ImFont* mono, ImFont* callout, bool present) {
  ImFont* body = ImGui::GetFont();
  const ImGuiStyle& style = ImGui::GetStyle();
  // The numbers' column: fixed in the normal layout; in the projector layout as wide as the last frame's
  // widest line (within a third and a half of the window), the view taking the rest.
  const float avail = ImGui::GetContentRegionAvail().x;
  const float column =
      present ? std::clamp(readout_width_ + 2 * style.WindowPadding.x + style.ScrollbarSize, 0.3f * avail, 0.5f * avail)
              : std::round(500 * ui_scale);
  ImGui::BeginChild("lab controls", ImVec2(column, 0), true, present ? ImGuiWindowFlags_NoScrollbar : 0);
  if (!present) draw_controls(ui_scale);
  LabPage& shown = *pages_[size_t(current_)];
  if (shown.stiff_on) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.3f, 1));
    ImGui::TextWrapped("stiff: %s", shown.stiff_text());
    ImGui::PopStyleColor();
  }
  if (!present) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s",
                       shown.three_d() ? "drag a handle; drag elsewhere to orbit, the wheel zooms" : "drag a handle");
    ImGui::PopStyleColor();
    ImGui::Separator();
  }
  // The projector layout: the lines of numbers closer together, so a page's numbers fit the window's height.
  if (present)
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing,
                        ImVec2(style.ItemSpacing.x, std::round(0.1f * ImGui::GetFontSize())));
  ImGui::PushFont(mono);
  Readout readout(body, callout, key_column_);
  readout.set_overrides(handles_applied_ ? nullptr : &handles_);  // once: then the handles are the mouse's
  shown.draw_numbers(readout);
  handles_applied_ = true;
  key_column_ = readout.key_width();
  // The widest line drawn (the pages' own tables of numbers too), for the next frame's column.
  const ImGuiWindow* window = ImGui::GetCurrentWindow();
  readout_width_ = std::max(readout.line_width(), window->DC.CursorMaxPos.x - window->DC.CursorStartPos.x);
  last_ = std::move(readout);
  ImGui::PopFont();
  if (present) ImGui::PopStyleVar();
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::Text("%s", shown.title());
  // What the page computes, by the library's names: for the instructor, on hovering the title.
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("computed by %s", shown.function());
  ImVec2 at = ImGui::GetCursorScreenPos(), room = ImGui::GetContentRegionAvail();
  const ImVec2 origin = ImGui::GetMainViewport()->Pos;
  view_rect_[0] = at.x - origin.x;
  view_rect_[1] = at.y - origin.y;
  view_rect_[2] = room.x;
  view_rect_[3] = room.y;
  if (shown.three_d()) {
    view_.begin("lab view", room, ui_scale);
    shown.draw_3d(view_);
    view_.end();
  } else {
    canvas_.begin("lab canvas", room, shown.extent(), ui_scale);
    shown.draw_2d(canvas_);
    canvas_.end();
  }
  ImGui::EndGroup();
}

// The page picker, the arrows, Reset and the stiff preset (the normal layout; the projector one has keys).
void LabTab::draw_controls(float ui_scale) {
  LabPage& page = *pages_[size_t(current_)];
  ImGui::SetNextItemWidth(std::round(190 * ui_scale));
  if (ImGui::BeginCombo("page", page.name())) {
    for (int i = 0; i < int(pages_.size()); ++i)
      if (ImGui::Selectable(pages_[size_t(i)]->name(), i == current_)) show(i, false);
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("previous", ImGuiDir_Left) && current_ > 0) show(current_ - 1, false);
  ImGui::SameLine();
  if (ImGui::ArrowButton("next", ImGuiDir_Right) && current_ + 1 < int(pages_.size())) show(current_ + 1, false);
  ImGui::SameLine();
  if (ImGui::Button("Reset")) show(current_, false);
  ImGui::SameLine();
  if (ImGui::Button("Stiff preset")) show(current_, true);
}

}  // namespace rastray::viewer
