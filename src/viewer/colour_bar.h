// The colour bars under the panels, drawn with ImGui: the symlog ramp of the signed depth map (heatmap.h's
// map and colours, the same functions the CLI's heatmap PNG uses), the grey ramp of the colour difference,
// and the cost view's viridis ramp on its log scale. The words around them (what they show, the swatches of
// the special colours) are facts (diff_facts.cpp, loop_facts.cpp).
#pragma once
#include <cstdint>
#include <string>

namespace rastray::viewer {

struct ColourBarLabels {
  std::string left = "left", right = "right";
};

// The height a bar takes with its tick labels and the spacing below, in the current font.
float colour_bar_height();
// Each draws its bar at the cursor, `width` wide, ticks labelled below, and advances the cursor by
// colour_bar_height().
void draw_depth_bar(double depth_scale, float width);  // ticks at 0, +-scale/1000 ... +-scale
void draw_grey_bar(float color_gain, float width);  // 0 (equal) to 255 / gain levels
void draw_cost_bar(uint32_t max, float width);  // viridis from 0 to max, ticks at 1, 10, 100, ...

}  // namespace rastray::viewer
