// The words around each panel, readable from the back of a room: above it the side, the loop and what it
// is doing (its time, or a progress bar); below it the frame's numbers (loops) or the key and the diff's
// numbers (diff panel).
#pragma once
#include <string>
#include <vector>

#include "viewer/colour_bar.h"
#include "viewer/diff_panel.h"
#include "viewer/loop_panel.h"

struct ImFont;

namespace rastray::viewer {

struct PanelLabel {
  std::string title;  // "LEFT  raster"
  unsigned colour = 0xFFFFFFFF;
  std::string subtitle;  // what the loop is: "triangle -> pixel: edge functions, z-buffer"
  std::string status;  // "38 ms", or the error (the progress bar's text when there is one)
  bool error = false;
  float progress = -1;  // >= 0: a progress bar instead of the status
};

// What the renderer's loop is, in a few words.
const char* loop_description(const std::string& renderer);

PanelLabel loop_label(int side, const std::string& renderer, const LoopPanel& panel, bool stepping,
                      const std::string& own = "");
// `referee_status`: the referee's progress, shown in the "who is right" mode.
PanelLabel diff_label(DiffMode mode, const std::string& left, const std::string& right,
                      const std::string& referee_status);
// Three lines, clipped to `width`, so the three panels' images line up.
// The label's height at `width`: title, subtitle and status each wrapped to the width.
float panel_label_height(const PanelLabel& label, float width);
// Draws it in a box `height` high (at least panel_label_height: nothing is cut).
void draw_panel_label(const PanelLabel& label, float width, float height);

// Words left to right, as many to a line as fit `width`.
void draw_flowing(const std::vector<std::string>& items, float width);

void draw_loop_stats(const LoopPanel& panel, ImFont* mono, float width);
void draw_diff_stats(const DiffPanel& diff, const DiffSettings& settings, const ColourBarLabels& names, ImFont* mono,
                     float width);

}  // namespace rastray::viewer
