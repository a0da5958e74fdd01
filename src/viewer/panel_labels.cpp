#include "viewer/panel_labels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <imgui.h>
#include "renderers/registry.h"

namespace rastray::viewer {

namespace {
std::string milliseconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.0f ms" : "%.1f s", s < 10 ? s * 1000 : s);
  return buf;
}
// The diff's mode in a few words, for its label.
const char* diff_mode_words(DiffMode mode) {
  switch (mode) {
    case DiffMode::Color:
      return "colour";
    case DiffMode::Mismatches:
      return "mismatches";
    case DiffMode::Shadows:
      return "shadows";
    default:
      return "signed depth";
  }
}

// The raycaster's rung in words, for its subtitle.
std::string accel_words(AccelStructure a) {
  switch (a) {
    case AccelStructure::None:
      return "every primitive";
    case AccelStructure::Sphere:
      return "a bounding sphere per object";
    case AccelStructure::Box:
      return "a bounding box per object";
    case AccelStructure::Grid:
      return "a uniform grid";
    case AccelStructure::KdTree:
      return "a kd-tree";
    case AccelStructure::BvhMedian:
      return "a BVH (median splits)";
    default:
      return "BVH";
  }
}
}  // namespace

const char* loop_description(const std::string& renderer) {
  if (renderer == "your trace")
    return "your loop, replayed from its trace: each accepted test in a flat colour per primitive";
  const RendererEntry* e = find_renderer(renderer);
  return e ? e->description.data() : "";  // the table's words are string literals
}

PanelLabel loop_label(int side, const std::string& renderer, const LoopPanel& panel, bool stepping,
                      const std::string& own) {
  const RenderResult& r = panel.result();
  PanelLabel l;
  l.title = std::string(side == 0 ? "LEFT  " : "RIGHT  ") + (renderer.empty() ? "..." : renderer);
  l.colour = side == 0 ? IM_COL32(255, 165, 40, 255) : IM_COL32(90, 200, 255, 255);
  l.subtitle = loop_description(renderer);
  // What this side alone was set to (--left-set, a lesson, the variants' "set for"), in the title.
  if (!own.empty()) l.title += "   " + own;
  // The fast loops' rungs, when they are not the defaults the descriptions name (stepping walks the BVH).
  if (renderer == "raytrace" && r.frame && !stepping && r.options.accel != AccelStructure::Bvh)
    l.subtitle = "pixel → triangle: " + accel_words(r.options.accel) + ", closest hit";
  if (renderer == "raster" && r.frame && !stepping && r.options.raster_traversal != RasterTraversal::Tiles)
    l.subtitle += " (" + std::string(name_of(r.options.raster_traversal, kRasterTraversalNames)) + ")";
  // The analytic shapes' settings, when not the defaults, on the status line (the subtitle is full at 1280 px):
  // the root finder on the ray side, the level on the other.
  const bool rays = renderer.rfind("raytrace", 0) == 0;
  std::string shapes;
  if (rays && !(r.options.roots == geometry::RootFinding{}))
    shapes = "   torus roots: " + std::string(name_of(r.options.roots.method, kRootFinderNames)) + ", bound " +
             std::string(name_of(r.options.roots.bound, kRootBoundNames));
  if (!rays && r.options.tessellation > 0 && own.find("tessellation") == std::string::npos)
    shapes = "   " + std::to_string(r.options.tessellation) + " segments";
  if (stepping) {
    l.status = "stepping";
  } else if (!r.error.empty()) {
    l.status = r.error;
    l.error = true;
  } else if (!r.frame) {
    l.status = "rendering...";
  } else if (!r.complete) {
    l.progress = float(r.fraction);
    // The time left, from the rate so far (the rows cost about alike: the naive loops test every primitive).
    char buf[96];
    const std::string left =
        r.fraction > 0.02 ? ", about " + milliseconds(r.time_s * (1 - r.fraction) / r.fraction) + " left" : "";
    std::snprintf(buf, sizeof buf, "rows %.0f%%  %s%s", r.fraction * 100, milliseconds(r.time_s).c_str(), left.c_str());
    l.status = buf;
  } else {
    l.status = milliseconds(r.time_s) + (r.progressive ? " (row by row)" : "");
    if (panel.renders() > 1)
      l.status += "   mean " + milliseconds(panel.mean_time_s()) + " over " + std::to_string(panel.renders());
    l.status += shapes;
  }
  return l;
}

PanelLabel diff_label(DiffMode mode, const std::string& left, const std::string& right,
                      const std::string& referee_status) {
  PanelLabel l;
  l.title = mode == DiffMode::Referee ? "DIFF  who is right" : "DIFF  left - right";
  l.colour = IM_COL32(235, 235, 235, 255);
  l.subtitle = left + " vs " + right;
  l.status = mode == DiffMode::Referee ? referee_status : diff_mode_words(mode);
  return l;
}

float panel_label_height(const PanelLabel& label, float width) {
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  float h = 0;
  int lines = 0;
  for (const std::string* text : {&label.title, &label.subtitle, &label.status}) {
    if (text->empty()) continue;
    h += ImGui::CalcTextSize(text->c_str(), nullptr, false, width).y + spacing;
    ++lines;
  }
  return std::max(h, lines * ImGui::GetTextLineHeightWithSpacing());
}

void draw_panel_label(const PanelLabel& label, float width, float height) {
  ImGui::BeginChild("label", ImVec2(width, height), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PushTextWrapPos(width);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(label.colour));
  ImGui::TextWrapped("%s", label.title.c_str());
  ImGui::PopStyleColor();
  if (!label.subtitle.empty()) ImGui::TextWrapped("%s", label.subtitle.c_str());
  if (label.progress < 0 && !label.error && label.status.empty()) {
    // nothing more: the status is in the title
  } else if (label.progress >= 0) {
    ImGui::ProgressBar(label.progress, ImVec2(width, ImGui::GetTextLineHeight()), label.status.c_str());
  } else if (label.error) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
    ImGui::TextWrapped("%s", label.status.c_str());
    ImGui::PopStyleColor();
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", label.status.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
}

}  // namespace rastray::viewer
