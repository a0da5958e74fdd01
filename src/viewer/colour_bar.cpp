#include "viewer/colour_bar.h"

#include "compare/mismatch_words.h"
#include "viewer/shadow_view.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/image/cost_image.h"
#include "common/image/heatmap.h"
#include "viewer/panel_labels.h"
#include "viewer/referee_view.h"

namespace rastray::viewer {

namespace {
ImU32 to_imgui(glm::u8vec3 c) { return IM_COL32(c.r, c.g, c.b, 255); }

std::string format_value(double v) {
  char buf[32];
  if (v == 0) return "0";
  std::snprintf(buf, sizeof buf, "%+.2g", v);
  return buf;
}

struct Swatch {
  glm::u8vec3 colour;
  std::string text;
  std::string tooltip = {};  // shown when the swatch is hovered (what a class means)
};

// Colour squares with their meaning, as many to a line as fit `width`.
void swatches(const std::vector<Swatch>& items, float width) {
  const float h = ImGui::GetTextLineHeight(), gap = ImGui::GetStyle().ItemSpacing.x;
  float x = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    float w = h + gap + ImGui::CalcTextSize(items[i].text.c_str()).x;
    if (i && x + 2 * gap + w <= width) {
      ImGui::SameLine(0, 2 * gap);
      x += 2 * gap + w;
    } else {
      x = w;
    }
    ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddRectFilled(p, ImVec2(p.x + h, p.y + h), to_imgui(items[i].colour));
    ImGui::GetWindowDrawList()->AddRect(p, ImVec2(p.x + h, p.y + h), IM_COL32(200, 200, 200, 255));
    ImGui::Dummy(ImVec2(h, h));
    const bool hovered = ImGui::IsItemHovered();
    ImGui::SameLine();
    if (w > width) {  // wider than the column alone: wrapped beside its square, never cut
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width - h - gap);
      ImGui::TextWrapped("%s", items[i].text.c_str());
      ImGui::PopTextWrapPos();
      x = width;
    } else {
      ImGui::TextUnformatted(items[i].text.c_str());
    }
    if (!items[i].tooltip.empty() && (hovered || ImGui::IsItemHovered())) ImGui::SetTooltip("%s", items[i].tooltip.c_str());
  }
}

// The symlog depth bar: position t in [-1, 1] along the bar, colour diverging_color(t).
void depth_bar(double scale, float width, const ColourBarLabels& names) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float bar_h = ImGui::GetTextLineHeight() * 0.9f;
  ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::TextWrapped("eye depth %s - %s (scene units, symlog)", names.left.c_str(), names.right.c_str());
  ImGui::PopTextWrapPos();
  p = ImGui::GetCursorScreenPos();
  constexpr int kSteps = 200;
  for (int i = 0; i < kSteps; ++i) {
    double t0 = -1.0 + 2.0 * i / kSteps, t1 = -1.0 + 2.0 * (i + 1) / kSteps;
    float x0 = p.x + float((t0 + 1) / 2 * width), x1 = p.x + float((t1 + 1) / 2 * width);
    draw->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 + 0.5f, p.y + bar_h), to_imgui(diverging_color(0.5 * (t0 + t1))));
  }
  draw->AddRect(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(200, 200, 200, 255));
  // Ticks at 0, +-scale/1000, +-scale/100, +-scale/10, +-scale. Labels at 0 and +-scale always, and at
  // +-scale/100 where they do not run into those (a narrow bar, a large UI scale).
  const double ticks[] = {-1, -0.1, -0.01, -0.001, 0, 0.001, 0.01, 0.1, 1};
  const float label_y = p.y + bar_h + 5;
  struct Label {
    float x0, x1;
    std::string text;
  };
  std::vector<Label> placed;
  auto place = [&](double f, bool optional) {
    double v = f * scale;
    float x = p.x + float((heatmap_position(v, scale) + 1) / 2 * width);
    std::string text = format_value(v);
    float tw = ImGui::CalcTextSize(text.c_str()).x, pad = ImGui::CalcTextSize(" ").x;
    float x0 = std::clamp(x - tw / 2, p.x, p.x + width - tw);
    for (const Label& l : placed)
      if (x0 < l.x1 + pad && x0 + tw + pad > l.x0) {
        if (optional) return;
      }
    placed.push_back({x0, x0 + tw, text});
  };
  for (double f : ticks) {
    float x = p.x + float((heatmap_position(f * scale, scale) + 1) / 2 * width);
    draw->AddLine(ImVec2(x, p.y + bar_h), ImVec2(x, p.y + bar_h + 4), IM_COL32(230, 230, 230, 255));
  }
  for (double f : {-1.0, 0.0, 1.0}) place(f, false);
  for (double f : {-0.01, 0.01}) place(f, true);
  for (const Label& l : placed) draw->AddText(ImVec2(l.x0, label_y), IM_COL32(230, 230, 230, 255), l.text.c_str());
  ImGui::Dummy(ImVec2(width, bar_h + 6 + ImGui::GetTextLineHeight()));
  swatches({{kHeatPositiveEnd, names.left + " farther"}, {kHeatNegativeEnd, names.left + " nearer"}}, width);
}
}  // namespace

void draw_colour_key(DiffMode mode, double depth_scale, float color_gain, float width, const ColourBarLabels& names) {
  switch (mode) {
    case DiffMode::SignedDepth:
      depth_bar(depth_scale, width, names);
      swatches({{kHeatEqual, "equal depth"},
                {kHeatPrimMismatch, "other primitive"},
                {kHeatOnlyA, names.left + " only"},
                {kHeatOnlyB, names.right + " only"},
                {kHeatMissBoth, "both miss"}},
               width);
      break;
    case DiffMode::Color: {
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
      ImGui::TextWrapped("largest channel difference, 8-bit sRGB levels");
      ImGui::PopTextWrapPos();
      ImDrawList* draw = ImGui::GetWindowDrawList();
      const float bar_h = ImGui::GetTextLineHeight() * 0.9f;
      ImVec2 p = ImGui::GetCursorScreenPos();
      draw->AddRectFilledMultiColor(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(0, 0, 0, 255),
                                    IM_COL32(255, 255, 255, 255), IM_COL32(255, 255, 255, 255), IM_COL32(0, 0, 0, 255));
      draw->AddRect(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(200, 200, 200, 255));
      char right[48];
      std::snprintf(right, sizeof right, ">= %.0f levels", 255.0 / color_gain);
      draw->AddText(ImVec2(p.x, p.y + bar_h + 3), IM_COL32(230, 230, 230, 255), "0 (equal)");
      draw->AddText(ImVec2(p.x + width - ImGui::CalcTextSize(right).x, p.y + bar_h + 3), IM_COL32(230, 230, 230, 255),
                    right);
      ImGui::Dummy(ImVec2(width, bar_h + 6 + ImGui::GetTextLineHeight()));
      break;
    }
    case DiffMode::Mismatches:
      ImGui::TextUnformatted("pixels the two loops classify differently");
      swatches({{kHeatOnlyA, names.left + " only"},
                {kHeatOnlyB, names.right + " only"},
                {kHeatPrimMismatch, "other primitive"}},
               width);
      break;
    case DiffMode::Referee:
      break;  // draw_referee_key: it needs the judgement
    case DiffMode::Shadows:
      swatches({{kShadowLitBoth, "lit on both"},
                {kShadowBoth, "shadow on both"},
                {kShadowLeftOnly, "shadow: left only"},
                {kShadowRightOnly, "shadow: right only"},
                {kShadowOtherLights, "other lights"},
                {kShadowNothing, "no common surface"}},
               width);
      break;
  }
}

void draw_cost_key(const std::string& what, uint32_t max, float width) {
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  if (what.empty()) {
    ImGui::TextWrapped("no cost map: this loop records none (or its frame is still coming)");
    ImGui::PopTextWrapPos();
    return;
  }
  ImGui::TextWrapped("work per pixel: %s, log scale", what.c_str());
  ImGui::PopTextWrapPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float bar_h = ImGui::GetTextLineHeight() * 0.9f;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  constexpr int kSteps = 128;
  for (int i = 0; i < kSteps; ++i) {
    float x0 = p.x + width * i / kSteps, x1 = p.x + width * (i + 1) / kSteps;
    draw->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 + 0.5f, p.y + bar_h), to_imgui(viridis((i + 0.5) / kSteps)));
  }
  draw->AddRect(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(200, 200, 200, 255));
  // Ticks at 0, 1, 10, 100, ... and max, on cost_position's log scale; labels left to right, skipping any
  // that would run into the one before (max's label always shows, at the right end).
  std::vector<std::pair<double, std::string>> ticks = {{0, "0"}};
  for (double v = 1; v < max; v *= 10)
    ticks.push_back({v, v >= 1e6   ? std::to_string(int(v / 1e6)) + "M"
                        : v >= 1e3 ? std::to_string(int(v / 1e3)) + "k"
                                   : std::to_string(int(v))});
  ticks.push_back({double(max), "max " + std::to_string(max)});
  const float pad = ImGui::CalcTextSize("  ").x, label_y = p.y + bar_h + 5;
  const float max_w = ImGui::CalcTextSize(ticks.back().second.c_str()).x;
  float last_end = -1e9f;
  for (size_t i = 0; i < ticks.size(); ++i) {
    const bool last = i + 1 == ticks.size();
    float x = p.x + float(cost_position(ticks[i].first, max)) * width;
    draw->AddLine(ImVec2(x, p.y + bar_h), ImVec2(x, p.y + bar_h + 4), IM_COL32(230, 230, 230, 255));
    float tw = ImGui::CalcTextSize(ticks[i].second.c_str()).x;
    float x0 = std::clamp(x - tw / 2, p.x, p.x + width - tw);
    if (!last && (x0 < last_end + pad || x0 + tw + pad > p.x + width - max_w)) continue;
    draw->AddText(ImVec2(x0, label_y), IM_COL32(230, 230, 230, 255), ticks[i].second.c_str());
    last_end = x0 + tw;
  }
  ImGui::Dummy(ImVec2(width, bar_h + 6 + ImGui::GetTextLineHeight()));
}

void draw_referee_key(const RefereeResult* judged, const std::string& status, float width,
                      const ColourBarLabels& names) {
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  if (!judged) {
    ImGui::TextWrapped("the exact referee, once both frames are final: %s", status.c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const MismatchReport& r = judged->report;
  std::vector<Swatch> classes;
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c)
    if (r.count[c])
      classes.push_back(
          {mismatch_color(MismatchClass(c)), class_words(MismatchClass(c)) + " " + std::to_string(r.count[c]),
           mismatch_explanation(MismatchClass(c))});
  ImGui::TextWrapped(classes.empty() ? "the two frames show the same primitive and shadow on every pixel"
                                     : "where they differ, why (pixels):");
  ImGui::PopTextWrapPos();
  swatches(classes, width);
  // The verdicts, in words: which side the exact first hit (or the exact shadow rays) agrees with.
  std::vector<std::string> verdicts;
  for (Verdict v : {Verdict::LeftRight, Verdict::RightRight, Verdict::BothWrong, Verdict::Tie})
    verdicts.push_back(verdict_words(v, names.left, names.right) + ": " + std::to_string(r.verdicts[size_t(v)]) +
                       (v == Verdict::Tie ? "" : " ·"));
  draw_flowing(verdicts, width);
  // Classed pixels without a verdict: both sides show the same primitive; its depth (or shading) differs.
  uint64_t classed = 0;
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) classed += r.count[c];
  uint64_t judged_pixels = 0;
  for (size_t v = 1; v < size_t(Verdict::Count); ++v) judged_pixels += r.verdicts[v];
  if (classed > judged_pixels) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
    ImGui::TextWrapped("no verdict on %llu: both show the same primitive, at another depth or shade",
                       (unsigned long long)(classed - judged_pixels));
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
  }
}

}  // namespace rastray::viewer
