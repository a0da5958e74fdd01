#include "viewer/playground/playground_tab.h"

#include <imgui.h>
#include <cctype>
#include <cmath>

#include "viewer/playground/pages.h"

namespace rastray::viewer {

PlaygroundTab::PlaygroundTab() {
  tests_.push_back(make_segments_test());
  tests_.push_back(make_boxes_test());
  tests_.push_back(make_circles_test());
  tests_.push_back(make_triangles_test());
  tests_.push_back(make_polygons_test());
}

PlaygroundTab::~PlaygroundTab() = default;

bool PlaygroundTab::select(const std::string& name) {
  for (size_t i = 0; i < tests_.size(); ++i) {
    std::string n = tests_[i]->name();
    for (char& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!name.empty() && n.find(name) != std::string::npos) {
      current_ = int(i);
      return true;
    }
  }
  return false;
}

void PlaygroundTab::draw(float ui_scale, ImFont* mono) {
  PlaygroundTest& test = *tests_[size_t(current_)];
  const float column = std::round(470 * ui_scale);
  ImGui::BeginChild("playground controls", ImVec2(column, 0), true);
  ImGui::TextUnformatted("2D tests of the geometry library");
  for (int i = 0; i < int(tests_.size()); ++i)
    if (ImGui::Selectable(tests_[size_t(i)]->name(), i == current_)) current_ = i;
  ImGui::Separator();
  ImGui::Checkbox("snap to the 0.5 grid", &canvas_.snap);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("exact positions make the degenerate cases: collinear, touching, on an edge");
  ImGui::SameLine();
  if (ImGui::Button("Reset shapes")) test.reset();
  ImGui::TextDisabled("drag the round handles");
  ImGui::Separator();
  ImGui::TextDisabled("%s", test.function());
  ImGui::PushFont(mono);
  test.draw_numbers();
  ImGui::PopFont();
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::Text("%s", test.name());
  ImVec2 avail = ImGui::GetContentRegionAvail();
  canvas_.begin("canvas", avail, 7.5, ui_scale);
  test.draw_shapes(canvas_);
  canvas_.end();
  ImGui::EndGroup();
}

}  // namespace rastray::viewer
