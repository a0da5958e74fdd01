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

std::string thousands(uint64_t v) {
  std::string digits = std::to_string(v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}
}  // namespace

const char* loop_description(const std::string& renderer) {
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
    l.subtitle = "pixel → triangle: " + std::string(name_of(r.options.accel, kAccelNames)) + ", closest hit";
  if (renderer == "raster" && r.frame && !stepping && r.options.raster_traversal != RasterTraversal::Tiles)
    l.subtitle += " (" + std::string(name_of(r.options.raster_traversal, kRasterTraversalNames)) + ")";
  // The analytic shapes' settings, when not the defaults, on the status line (the subtitle is full at 1280 px):
  // the root finder on the ray side, the level on the other.
  const bool rays = renderer.rfind("raytrace", 0) == 0;
  std::string shapes;
  if (rays && !(r.options.roots == geometry::RootFinding{}))
    shapes = "   torus roots: " + std::string(name_of(r.options.roots.method, kRootFinderNames)) + ", bound " +
             std::string(name_of(r.options.roots.bound, kRootBoundNames));
  if (!rays && r.options.tessellation > 0) shapes = "   " + std::to_string(r.options.tessellation) + " segments";
  if (stepping) {
    l.status = "stepping (see below)";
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
  l.status = mode == DiffMode::Referee ? referee_status : diff_mode_name(mode);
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

void draw_flowing(const std::vector<std::string>& items, float width) {
  float x = 0;
  const float gap = ImGui::CalcTextSize("  ").x;
  for (size_t i = 0; i < items.size(); ++i) {
    float w = ImGui::CalcTextSize(items[i].c_str()).x;
    if (i && x + gap + w <= width) {
      ImGui::SameLine(0, gap);
      x += gap + w;
    } else {
      x = w;
    }
    if (w > width) {
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
      ImGui::TextWrapped("%s", items[i].c_str());  // wider than the column alone: wrapped, never cut
      ImGui::PopTextWrapPos();
      x = width;
    } else {
      ImGui::TextUnformatted(items[i].c_str());
    }
  }
}

void draw_loop_stats(const LoopPanel& panel, ImFont* mono, float width) {
  const FrameBuffer* f = panel.frame();
  if (!f) return;
  ImGui::PushFont(mono);
  const Counters& k = f->counters;
  // The counters in words: the rasterizer's "tests" are pixel coverage tests and its "shadow" counts are
  // shadow-map lookups; a raycaster's are ray-primitive tests and shadow rays.
  const std::string& renderer = panel.result().renderer;
  const bool raster = renderer == "raster" || renderer == "gl";
  std::vector<std::string> items = {std::to_string(f->width) + "x" + std::to_string(f->height),
                                    "covered " + thousands(f->covered_count()) + " px"};
  items.push_back((raster ? "coverage tests " : "ray-primitive tests ") + thousands(k.intersection_tests));
  if (k.shadow_rays) items.push_back((raster ? "shadow-map lookups " : "shadow rays ") + thousands(k.shadow_rays));
  if (k.bvh_nodes_visited) items.push_back("structure steps " + thousands(k.bvh_nodes_visited));  // nodes, cells
  if (k.depth_tests_passed || k.depth_tests_failed)
    items.push_back("depth tests: " + thousands(k.depth_tests_passed) + " won, " + thousands(k.depth_tests_failed) +
                    " behind");
  draw_flowing(items, width);
  ImGui::PopFont();
  // Where the time went (FrameBuffer::stages), so a slow side says why.
  if (panel.complete() && f->stages.size() > 1) {
    std::vector<std::string> stages;
    for (const StageTime& t : f->stages)
      if (t.seconds >= 0.0005 || t.name != "other") stages.push_back(t.name + " " + milliseconds(t.seconds));
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    draw_flowing(stages, width);
    ImGui::PopStyleColor();
  }
}

void draw_diff_stats(const DiffPanel& diff, const DiffSettings& settings, const ColourBarLabels& names, ImFont* mono,
                     float width) {
  if (settings.mode == DiffMode::Referee)
    draw_referee_key(diff.referee(), diff.referee_status(), width, names);
  else
    draw_colour_key(settings.mode, diff.scale(), settings.color_gain, width, names);
  const auto& report = diff.report();
  if (!report) return;
  if (settings.mode == DiffMode::Shadows) {
    const ShadowCounts& k = diff.shadow_counts();
    ImGui::PushFont(mono);
    if (!k.known)
      ImGui::TextWrapped("a side records no shadows (gl's are inside its shader)");
    else
      draw_flowing({"shadow on the left only " + thousands(k.left_only) + " px",
                    "on the right only " + thousands(k.right_only) + " px",
                    "on both " + thousands(k.shadow_both) + " px", "lit on both " + thousands(k.lit_both) + " px"},
                   width);
    ImGui::PopFont();
    return;
  }
  ImGui::PushFont(mono);
  char depth[64], colour[64];
  std::snprintf(depth, sizeof depth, "depth |d| mean %.2g max %.2g", report->depth_abs.mean, report->depth_abs.max);
  if (std::isinf(report->color.psnr))
    std::snprintf(colour, sizeof colour, "colour identical");
  else
    std::snprintf(colour, sizeof colour, "colour max %.0f PSNR %.1f dB", report->color.max, report->color.psnr);
  draw_flowing(
      {"coverage mismatch " + thousands(report->coverage_mismatch),
       "primitive mismatch " + thousands(report->prim_mismatch), depth, colour, diff.report_final() ? "" : "(so far)"},
      width);
  ImGui::PopFont();
}

}  // namespace rastray::viewer
