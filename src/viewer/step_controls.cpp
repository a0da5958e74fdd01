#include "viewer/step_controls.h"

#include <imgui.h>
#include <cstdio>
#include <string>
#include <vector>

#include "renderers/registry.h"
#include "viewer/panel_labels.h"

namespace rastray::viewer {

namespace {
bool key_pressed(ImGuiKey key) { return !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(key)); }
}  // namespace

void handle_step_keys(StepSession& session, const PlaySettings& play) {
  if (session.done()) return;
  if (key_pressed(ImGuiKey_Space)) session.play(!session.playing());
  if (!play.arrows_walk_lesson && key_pressed(ImGuiKey_RightArrow)) session.step(StepUnit::Outer, 1, play);
  if (key_pressed(ImGuiKey_DownArrow)) session.step(StepUnit::Inner, 1, play);
  if (key_pressed(ImGuiKey_End)) session.run_to_end();
}

StepControlsOutcome draw_step_controls(StepSession& session, PlaySettings& play) {
  StepControlsOutcome out;
  handle_step_keys(session, play);
  bool done = session.done();
  ImGui::BeginDisabled(done);
  if (ImGui::Button(session.playing() ? "Pause" : "Play")) session.play(!session.playing());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("space");
  ImGui::SameLine();
  if (ImGui::Button("Step inner")) session.step(StepUnit::Inner, 1, play);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("one test: a pixel of the triangle, or a primitive (node) for the pixel (down arrow)");
  ImGui::SameLine();
  if (ImGui::Button("Step outer")) session.step(StepUnit::Outer, 1, play);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("finish the current triangle (rasterizer) or pixel (raycaster) (right arrow)");
  ImGui::SameLine();
  if (ImGui::Button("Step block")) session.step(StepUnit::Block, 1, play);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a row of pixels, a tile, or a primitive's pass over the screen");
  ImGui::SameLine();
  if (ImGui::Button("Run to end")) session.run_to_end();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("End");
  ImGui::EndDisabled();
  ImGui::SameLine();
  out.restart = ImGui::Button("Restart");
  ImGui::SameLine();
  out.leave = ImGui::Button("Back to full renders");

  ImGui::PushItemWidth(ImGui::GetFontSize() * 7);
  int unit = play.unit == StepUnit::Inner ? 0 : play.unit == StepUnit::Outer ? 1 : 2;
  const char* units[] = {"inner steps", "outer steps", "blocks"};
  if (ImGui::Combo("play", &unit, units, 3))
    play.unit = unit == 0 ? StepUnit::Inner : unit == 1 ? StepUnit::Outer : StepUnit::Block;
  ImGui::SameLine();
  ImGui::PushItemWidth(ImGui::GetFontSize() * 12);
  float speed = float(play.steps_per_second);
  if (ImGui::SliderFloat("per second", &speed, 1.0f, 1e6f, "%.0f", ImGuiSliderFlags_Logarithmic))
    play.steps_per_second = speed;
  ImGui::PopItemWidth();
  ImGui::PopItemWidth();
  ImGui::SameLine();
  ImGui::Checkbox("lockstep by work", &play.lockstep);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the left loop takes the steps; the right runs until it has done as many tests\n"
        "(coverage, ray-primitive and BVH box tests): both loops at the same cost");
  if (!session.parting().empty())
    ImGui::TextWrapped("your trace beside %s: %s", session.renderer(1).c_str(), session.parting().c_str());
  if (session.running_to_end()) {
    ImGui::SameLine();
    ImGui::TextUnformatted("running to the end...");
  }
  return out;
}

}  // namespace rastray::viewer
