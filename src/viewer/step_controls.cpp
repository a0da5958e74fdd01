#include "viewer/step_controls.h"

#include <imgui.h>
#include <cstdio>
#include <string>
#include <vector>

#include "renderers/registry.h"
#include "viewer/panel_labels.h"

namespace rastray::viewer {

namespace {
// What one outer and one inner iteration are, in this loop's terms.
struct LoopWords {
  const char* outer;
  const char* inner;
};
LoopWords words_of(const std::string& loop) {
  const RendererEntry* e = find_renderer(loop);
  if (!e || e->outer_unit.empty()) return {"outer", "inner"};
  return {e->outer_unit.data(), e->inner_unit.data()};  // the table's words are string literals
}
}  // namespace

namespace {
bool key_pressed(ImGuiKey key) { return !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(key)); }
}  // namespace

StepControlsOutcome draw_step_controls(StepSession& session, PlaySettings& play) {
  StepControlsOutcome out;
  bool done = session.done();
  // Keys, for the lecture: space plays and pauses, right arrow steps outer, down arrow inner, End runs on.
  if (!done) {
    if (key_pressed(ImGuiKey_Space)) session.play(!session.playing());
    if (!play.arrows_walk_lesson && key_pressed(ImGuiKey_RightArrow)) session.step(StepUnit::Outer, 1, play);
    if (key_pressed(ImGuiKey_DownArrow)) session.step(StepUnit::Inner, 1, play);
    if (key_pressed(ImGuiKey_End)) session.run_to_end();
  }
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
  if (session.running_to_end()) {
    ImGui::SameLine();
    ImGui::TextUnformatted("running to the end...");
  }
  return out;
}

void draw_cursor_state(const char* label, const LoopCursor* cursor, ImFont* mono, const Scene* scene) {
  if (!cursor) {
    ImGui::Text("%s: this loop cannot be stepped", label);
    return;
  }
  CursorPosition at = cursor->position();
  LoopWords w = words_of(cursor->loop());
  ImGui::Text("%s: %s, %s", label, cursor->loop().c_str(), phase_name(at.phase));
  float fraction = at.outer_total ? float(double(at.outer) / double(at.outer_total)) : 0.0f;
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%llu / %llu %s", (unsigned long long)at.outer,
                (unsigned long long)at.outer_total, w.outer);
  ImGui::ProgressBar(cursor->done() ? 1.0f : fraction, ImVec2(-1, 0), overlay);
  // The rasterizer's triangles are the scene's and its tessellations': say which are which.
  if (scene && std::string(w.outer) == "triangles" && at.outer_total > scene->triangles.size())
    ImGui::TextDisabled("%zu in the scene + %llu from tessellating its spheres and shapes", scene->triangles.size(),
                        (unsigned long long)(at.outer_total - scene->triangles.size()));
  ImGui::PushFont(mono);
  char buf[160];
  std::vector<std::string> items;
  if (at.inner_total)
    std::snprintf(buf, sizeof buf, "inner %llu / %llu %s", (unsigned long long)at.inner,
                  (unsigned long long)at.inner_total, w.inner);
  else
    std::snprintf(buf, sizeof buf, "inner %llu %s", (unsigned long long)at.inner, w.inner);
  items.push_back(buf);
  if (at.prim != kNoPrim) items.push_back("primitive " + std::to_string(at.prim));
  if (at.triangle >= 0) items.push_back("raster triangle " + std::to_string(at.triangle));
  if (at.node >= 0) items.push_back("BVH node " + std::to_string(at.node));
  if (at.x >= 0) items.push_back("pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) + ")");
  const LastTest& t = cursor->last_test();
  if (t.performed) {
    std::string s = t.covered ? "hit" : "missed";
    if (t.node_entered) s = *t.node_entered ? "box entered" : "box missed";
    if (t.depth_passed) s += *t.depth_passed ? ", depth passed" : ", depth failed";
    items.push_back("last test: " + s);
  }
  const Counters& k = cursor->frame().counters;
  // The counters in words (a rasterizer's tests are coverage tests, its shadow counts shadow-map lookups).
  const bool raster = cursor->loop() == "raster";
  std::snprintf(buf, sizeof buf, "%s %llu", raster ? "coverage tests" : "ray-primitive tests",
                (unsigned long long)k.intersection_tests);
  items.push_back(buf);
  if (k.depth_tests_passed || k.depth_tests_failed) {
    std::snprintf(buf, sizeof buf, "depth tests: %llu won, %llu behind", (unsigned long long)k.depth_tests_passed,
                  (unsigned long long)k.depth_tests_failed);
    items.push_back(buf);
  }
  std::snprintf(buf, sizeof buf, "%s %llu", raster ? "shadow-map lookups" : "shadow rays",
                (unsigned long long)k.shadow_rays);
  items.push_back(buf);
  if (k.bvh_nodes_visited) {
    std::snprintf(buf, sizeof buf, "BVH nodes %llu", (unsigned long long)k.bvh_nodes_visited);
    items.push_back(buf);
  }
  std::snprintf(buf, sizeof buf, "work %llu tests", (unsigned long long)cursor->work());
  items.push_back(buf);
  draw_flowing(items, ImGui::GetContentRegionAvail().x);
  ImGui::PopFont();
}

}  // namespace rastray::viewer
