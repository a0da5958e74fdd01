#include "viewer/colour_bar.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/image/cost_image.h"
#include "common/image/heatmap.h"

namespace rastray::viewer {

namespace {
ImU32 to_imgui(glm::u8vec3 c) { return IM_COL32(c.r, c.g, c.b, 255); }
constexpr ImU32 kTickColour = IM_COL32(230, 230, 230, 255);

std::string format_value(double v) {
  char buf[32];
  if (v == 0) return "0";
  std::snprintf(buf, sizeof buf, "%+.2g", v);
  return buf;
}

float bar_thickness() { return ImGui::GetTextLineHeight() * 0.9f; }

// Reserves the bar's room (the bar, 5 px, the labels' line) so the next item goes below it.
void end_bar(float width) { ImGui::Dummy(ImVec2(width, bar_thickness() + 6 + ImGui::GetTextLineHeight())); }
}  // namespace

float colour_bar_height() { return bar_thickness() + 6 + ImGui::GetTextLineHeight() + ImGui::GetStyle().ItemSpacing.y; }

// The symlog depth bar: position t in [-1, 1] along the bar, colour diverging_color(t).
void draw_depth_bar(double scale, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float bar_h = bar_thickness();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  constexpr int kSteps = 200;
  for (int i = 0; i < kSteps; ++i) {
    double t0 = -1.0 + 2.0 * i / kSteps, t1 = -1.0 + 2.0 * (i + 1) / kSteps;
    float x0 = p.x + float((t0 + 1) / 2 * width), x1 = p.x + float((t1 + 1) / 2 * width);
    draw->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 + 0.5f, p.y + bar_h), to_imgui(diverging_color(0.5 * (t0 + t1))));
  }
  draw->AddRect(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(200, 200, 200, 255));
  // Ticks at 0, +-scale/1000, +-scale/100, +-scale/10, +-scale. Labels at 0 and +-scale always, and at
  // +-scale/100 where they do not run into those (a narrow bar, large type).
  const double ticks[] = {-1, -0.1, -0.01, -0.001, 0, 0.001, 0.01, 0.1, 1};
  const float label_y = p.y + bar_h + 5;
  struct Label {
    float x0, x1;
    std::string text;
  };
  std::vector<Label> placed;
  const float pad = ImGui::CalcTextSize("  ").x;
  auto place = [&](double f, bool optional) {
    double v = f * scale;
    float x = p.x + float((heatmap_position(v, scale) + 1) / 2 * width);
    std::string text = format_value(v);
    float tw = ImGui::CalcTextSize(text.c_str()).x;
    float x0 = std::clamp(x - tw / 2, p.x, p.x + width - tw);
    for (const Label& l : placed)
      if (optional && x0 < l.x1 + pad && x0 + tw + pad > l.x0) return;
    placed.push_back({x0, x0 + tw, text});
  };
  for (double f : ticks) {
    float x = p.x + float((heatmap_position(f * scale, scale) + 1) / 2 * width);
    draw->AddLine(ImVec2(x, p.y + bar_h), ImVec2(x, p.y + bar_h + 4), kTickColour);
  }
  // The ends first, then 0 where it does not run into them, then the hundredths.
  place(-1.0, false);
  place(1.0, false);
  place(0.0, true);
  for (double f : {-0.01, 0.01}) place(f, true);
  for (const Label& l : placed) draw->AddText(ImVec2(l.x0, label_y), kTickColour, l.text.c_str());
  end_bar(width);
}

void draw_grey_bar(float color_gain, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float bar_h = bar_thickness();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  draw->AddRectFilledMultiColor(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(0, 0, 0, 255),
                                IM_COL32(255, 255, 255, 255), IM_COL32(255, 255, 255, 255), IM_COL32(0, 0, 0, 255));
  draw->AddRect(p, ImVec2(p.x + width, p.y + bar_h), IM_COL32(200, 200, 200, 255));
  char right[48];
  std::snprintf(right, sizeof right, "≥ %.0f levels", 255.0 / color_gain);
  const char* left = ImGui::CalcTextSize("0 (equal)").x + ImGui::CalcTextSize(right).x < width ? "0 (equal)" : "0";
  draw->AddText(ImVec2(p.x, p.y + bar_h + 5), kTickColour, left);
  draw->AddText(ImVec2(p.x + width - ImGui::CalcTextSize(right).x, p.y + bar_h + 5), kTickColour, right);
  end_bar(width);
}

void draw_cost_bar(uint32_t max, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float bar_h = bar_thickness();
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
  ticks.push_back({double(max), std::to_string(max)});
  const float pad = ImGui::CalcTextSize("  ").x, label_y = p.y + bar_h + 5;
  const float max_w = ImGui::CalcTextSize(ticks.back().second.c_str()).x;
  float last_end = -1e9f;
  for (size_t i = 0; i < ticks.size(); ++i) {
    const bool last = i + 1 == ticks.size();
    float x = p.x + float(cost_position(ticks[i].first, max)) * width;
    draw->AddLine(ImVec2(x, p.y + bar_h), ImVec2(x, p.y + bar_h + 4), kTickColour);
    float tw = ImGui::CalcTextSize(ticks[i].second.c_str()).x;
    float x0 = std::clamp(x - tw / 2, p.x, p.x + width - tw);
    if (!last && (x0 < last_end + pad || x0 + tw + pad > p.x + width - max_w)) continue;
    draw->AddText(ImVec2(x0, label_y), kTickColour, ticks[i].second.c_str());
    last_end = x0 + tw;
  }
  end_bar(width);
}

}  // namespace rastray::viewer
