// The words over each panel, readable from the back of a room: the side, the loop, what the loop is (kept in
// every layout: "triangle → pixel" or "pixel → triangle" is the lecture's point) and what it is doing (its
// time, or a progress bar). The figures below a panel are facts (panel_facts.h).
#pragma once
#include <string>

#include "viewer/diff_panel.h"
#include "viewer/loop_panel.h"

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

}  // namespace rastray::viewer
