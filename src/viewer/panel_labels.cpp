#include "viewer/panel_labels.h"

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

PanelLabel loop_label(int side, const std::string& renderer, const LoopPanel& panel, bool stepping) {
  const RenderResult& r = panel.result();
  PanelLabel l;
  l.title = std::string(side == 0 ? "LEFT  " : "RIGHT  ") + (renderer.empty() ? "..." : renderer);
  l.colour = side == 0 ? IM_COL32(255, 165, 40, 255) : IM_COL32(90, 200, 255, 255);
  l.subtitle = loop_description(renderer);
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
    char buf[64];
    std::snprintf(buf, sizeof buf, "rows %.0f%%  %s", r.fraction * 100, milliseconds(r.time_s).c_str());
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

void draw_panel_label(const PanelLabel& label, float width) {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  ImGui::BeginChild("label", ImVec2(width, 3 * line), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(label.colour));
  ImGui::TextUnformatted(label.title.c_str());
  ImGui::PopStyleColor();
  ImGui::TextUnformatted(label.subtitle.c_str());
  if (label.progress >= 0) {
    ImGui::ProgressBar(label.progress, ImVec2(width, ImGui::GetTextLineHeight()), label.status.c_str());
  } else if (label.error) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", label.status.c_str());
  } else {
    ImGui::TextDisabled("%s", label.status.c_str());
  }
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
    ImGui::TextUnformatted(items[i].c_str());
  }
}

void draw_loop_stats(const LoopPanel& panel, ImFont* mono, float width) {
  const FrameBuffer* f = panel.frame();
  if (!f) return;
  ImGui::PushFont(mono);
  const Counters& k = f->counters;
  std::vector<std::string> items = {std::to_string(f->width) + "x" + std::to_string(f->height),
                                    "covered " + thousands(f->covered_count()) + " px",
                                    "tests " + thousands(k.intersection_tests), "shadow " + thousands(k.shadow_rays)};
  if (k.bvh_nodes_visited) items.push_back("nodes " + thousands(k.bvh_nodes_visited));  // or cells, boxes
  if (k.depth_tests_passed || k.depth_tests_failed)
    items.push_back("depth +" + thousands(k.depth_tests_passed) + " -" + thousands(k.depth_tests_failed));
  draw_flowing(items, width);
  ImGui::PopFont();
}

void draw_diff_stats(const DiffPanel& diff, const DiffSettings& settings, const ColourBarLabels& names, ImFont* mono,
                     float width) {
  if (settings.mode == DiffMode::Referee)
    draw_referee_key(diff.referee(), diff.referee_status(), width, names);
  else
    draw_colour_key(settings.mode, diff.scale(), settings.color_gain, width, names);
  const auto& report = diff.report();
  if (!report) return;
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
