// The diff panel's key, drawn with ImGui under the panel: the colour bar with its scale for the signed
// depth map (heatmap.h's symlog map and colours, the same functions the CLI's heatmap PNG uses), the grey
// ramp of the colour difference, the swatches of the mismatch colours, and for "who is right" the mismatch
// classes present with their counts and the referee's verdicts in words.
#pragma once
#include <cstdint>
#include <string>

#include "viewer/diff_panel.h"
#include "viewer/referee_job.h"

namespace rastray::viewer {

struct ColourBarLabels {
  std::string left = "left", right = "right";
};

// Draws the key for `mode` at the cursor, `width` pixels wide; advances the cursor below it.
void draw_colour_key(DiffMode mode, double depth_scale, float color_gain, float width, const ColourBarLabels& names);
// The cost view's key: the viridis bar on its log scale, 0 to `max` (ticks at 1, 10, 100, ...), under the
// words for what is counted (`what`: total_cost_words; empty: the frame has no cost map, and the key says so).
void draw_cost_key(const std::string& what, uint32_t max, float width);
// The "who is right" key: the classes the judgement found, each with its colour and pixel count, and the
// verdict line ("raytrace right: 1141 · raster right: 0 · both wrong: 0 · exact tie: 0"); before the
// judgement, `status` (why there is none yet).
void draw_referee_key(const RefereeResult* judged, const std::string& status, float width,
                      const ColourBarLabels& names);

}  // namespace rastray::viewer
