// What the instructor has chosen in the side-by-side tab: the two loops, the frame size, the renderer
// options (every variant the CLI has), how the panels and the diff are shown.
#pragma once
#include <array>
#include <string>

#include "common/shading/render_options.h"
#include "viewer/diff_panel.h"
#include "viewer/loop_panel.h"

namespace rastray::viewer {

// Fit: 1:1, or shrunk to fit; Fill: also enlarged by the largest whole factor that fits (each frame pixel a
// square block: a lesson's 160x120 frame is not a stamp); Actual: 1:1; Double: 2:1.
enum class PanelZoom { Fit, Fill, Actual, Double };

// The structure overlay: the raycaster's acceleration structure over its panel, the rasterizer's tiles
// over its panel; tree nodes (BVH, kd-tree) at `depth`.
inline constexpr int kMaxStructureDepth = 12;
struct StructureSettings {
  bool show = false;
  int depth = 4;
};

struct CompareSettings {
  std::string left = "raster", right = "raytrace";
  int width = 0, height = 0;  // 0: the scene camera's
  // Each side's renderer options: the same on both unless a lesson, --left-set / --right-set or the
  // variants' "set for" choice made them differ.
  std::array<RenderOptions, 2> options;
  int variants_for = 2;  // which side the Variants section edits: 0 left, 1 right, 2 both (the right follows the left)
  bool progressive = true;  // the naive loops row by row, shown as they come
  ShowMode show_left = ShowMode::Color, show_right = ShowMode::Color;
  DiffSettings diff;
  StructureSettings structure;
  PanelZoom zoom = PanelZoom::Fit;  // Fit shrinks the panels only when they do not fit at 1:1
};

}  // namespace rastray::viewer
