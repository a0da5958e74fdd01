// The diff panel's key, drawn with ImGui under the panel: the colour bar with its scale for the signed
// depth map (heatmap.h's symlog map and colours, the same functions the CLI's heatmap PNG uses), the grey
// ramp of the colour difference, and the swatches of the mismatch colours.
#pragma once
#include <string>

#include "viewer/diff_panel.h"

namespace rastray::viewer {

struct ColourBarLabels {
  std::string left = "left", right = "right";
};

// Draws the key for `mode` at the cursor, `width` pixels wide; advances the cursor below it.
void draw_colour_key(DiffMode mode, double depth_scale, float color_gain, float width, const ColourBarLabels& names);

}  // namespace rastray::viewer
