// What the instructor has chosen in the side-by-side tab: the two loops, the frame size, the renderer
// options (every variant the CLI has), how the panels and the diff are shown.
#pragma once
#include <string>

#include "common/render_options.h"
#include "viewer/diff_panel.h"
#include "viewer/loop_panel.h"

namespace rastray::viewer {

enum class PanelZoom { Fit, Actual, Double };

struct CompareSettings {
  std::string left = "raster", right = "raytrace";
  int width = 0, height = 0;        // 0: the scene camera's
  RenderOptions options;
  bool progressive = true;          // naive loops (and the fast ones) through their cursors, chunk by chunk
  ShowMode show_left = ShowMode::Color, show_right = ShowMode::Color;
  DiffSettings diff;
  PanelZoom zoom = PanelZoom::Fit;  // Fit shrinks the panels only when they do not fit at 1:1
};

// Renderers whose full frame takes long enough to be worth showing progressively.
inline bool is_naive(const std::string& renderer) { return renderer.find("naive") != std::string::npos; }

}  // namespace rastray::viewer
