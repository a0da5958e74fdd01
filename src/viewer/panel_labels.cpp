#include "viewer/panel_labels.h"

#include <cmath>
#include <cstdio>
#include <imgui.h>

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
  if (renderer == "raster") return "triangle → pixel: edge functions, z-buffer";
  if (renderer == "raster-naive") return "triangle → pixel: every pixel's ray test";
  if (renderer == "raytrace") return "pixel → triangle: BVH, closest hit";
  if (renderer == "raytrace-naive") return "pixel → triangle: every primitive";
  if (renderer == "gl") return "OpenGL reference: Mesa llvmpipe (OSMesa)";
  return "";
}

PanelLabel loop_label(int side, const LoopPanel& panel, bool stepping) {
  const RenderResult& r = panel.result();
  PanelLabel l;
  l.title = std::string(side == 0 ? "LEFT  " : "RIGHT  ") + (r.renderer.empty() ? "..." : r.renderer);
  l.colour = side == 0 ? IM_COL32(255, 165, 40, 255) : IM_COL32(90, 200, 255, 255);
  l.subtitle = loop_description(r.renderer);
  if (stepping) {
    l.status = "stepping (see below)";
  } else if (!r.error.empty()) {
    l.status = r.error;
    l.error = true;
  } else if (!r.frame) {
    l.status = "rendering...";
  } else if (!r.complete) {
    l.progress = float(r.fraction);
  } else {
    l.status = milliseconds(r.time_s) + (r.progressive ? " (progressive, 1 thread)" : "");
    if (panel.renders() > 1) l.status += "   mean " + milliseconds(panel.mean_time_s()) + " over " + std::to_string(panel.renders());
  }
  return l;
}

PanelLabel diff_label(DiffMode mode, const std::string& left, const std::string& right) {
  PanelLabel l;
  l.title = "DIFF  left - right";
  l.colour = IM_COL32(235, 235, 235, 255);
  l.subtitle = left + " vs " + right;
  l.status = diff_mode_name(mode);
  return l;
}

void draw_panel_label(const PanelLabel& label, float width) {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  ImGui::BeginChild("label", ImVec2(width, 3 * line), false, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(label.colour));
  ImGui::TextUnformatted(label.title.c_str());
  ImGui::PopStyleColor();
  ImGui::TextUnformatted(label.subtitle.c_str());
  if (label.progress >= 0) {
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "%.0f%%", label.progress * 100);
    ImGui::ProgressBar(label.progress, ImVec2(width, ImGui::GetTextLineHeight()), overlay);
  } else if (label.error) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", label.status.c_str());
  } else {
    ImGui::TextDisabled("%s", label.status.c_str());
  }
  ImGui::EndChild();
}

void draw_loop_stats(const LoopPanel& panel, ImFont* mono, float width) {
  const FrameBuffer* f = panel.frame();
  ImGui::PushFont(mono);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  if (f) {
    const Counters& k = f->counters;
    ImGui::Text("%dx%d  covered %s px", f->width, f->height, thousands(f->covered_count()).c_str());
    ImGui::Text("tests %s  shadow %s", thousands(k.intersection_tests).c_str(), thousands(k.shadow_rays).c_str());
    if (k.bvh_nodes_visited) ImGui::Text("BVH nodes %s", thousands(k.bvh_nodes_visited).c_str());
    else ImGui::Text("depth tests +%s / -%s", thousands(k.depth_tests_passed).c_str(), thousands(k.depth_tests_failed).c_str());
  }
  ImGui::PopTextWrapPos();
  ImGui::PopFont();
}

void draw_diff_stats(const DiffPanel& diff, const DiffSettings& settings, const ColourBarLabels& names, ImFont* mono,
                     float width) {
  draw_colour_key(settings.mode, diff.scale(), settings.color_gain, width, names);
  const auto& report = diff.report();
  if (!report) return;
  ImGui::PushFont(mono);
  ImGui::Text("coverage mismatch %s  primitive %s%s", thousands(report->coverage_mismatch).c_str(),
              thousands(report->prim_mismatch).c_str(), diff.report_final() ? "" : "  (so far)");
  ImGui::Text("depth |d| mean %.2g  max %.2g", report->depth_abs.mean, report->depth_abs.max);
  if (std::isinf(report->color.psnr)) ImGui::Text("colour: identical");
  else ImGui::Text("colour max %.0f/255  PSNR %.1f dB", report->color.max, report->color.psnr);
  ImGui::PopFont();
}

}  // namespace rastray::viewer
