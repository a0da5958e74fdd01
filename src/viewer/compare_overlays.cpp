// The compare tab's overlays on its panels: the stepping cursors' boxes and outlines, the pinned pixel's
// primitives and pin, the hovered pixel; each also kept in overlays_ for the screenshot's description.
#include <imgui.h>

#include "common/step/cursor_outline.h"
#include "renderers/loop_cursors.h"
#include "viewer/compare_colours.h"
#include "viewer/compare_tab.h"

namespace rastray::viewer {

void CompareTab::overlay_segments(int panel, const std::vector<ScreenSegment>& segments, unsigned colour) {
  // The left side's lines are wider and drawn first, so where both sides outline the same edge both show.
  draw_segments(rects_[panel], segments, colour, colour == kLeftColour ? 4.0f : 2.0f);
  auto& o = overlays_[panel].segments;
  o.insert(o.end(), segments.begin(), segments.end());
}

void CompareTab::overlay_box(int panel, const glm::ivec4& box, unsigned colour, float thickness) {
  draw_pixel_rect(rects_[panel], box, colour, thickness);
  overlays_[panel].boxes.push_back(box);
}

void CompareTab::draw_overlays(int panel) {
  overlays_[panel] = {};
  if (settings_.structure.show && panel < 2 && !stepping_) {
    const std::string& renderer = panels_[panel]->result().renderer;
    if (renderer == "raytrace") draw_structure(panel);
    if (renderer == "raster") draw_tiles(panel);
  }
  if (stepping_) {
    for (int side = 0; side < 2; ++side) {
      if (panel != side && panel != 2) continue;
      const LoopCursor* c = stepping_->cursor(side);
      if (!c || c->done()) continue;
      CursorPosition at = c->position();
      if (at.box_x1 >= at.box_x0) overlay_box(panel, {at.box_x0, at.box_y0, at.box_x1, at.box_y1}, kStepBoxColour, 1);
      overlay_segments(panel, at.outline, side_colour(side));
      if (at.x >= 0) overlay_box(panel, {at.x, at.y, at.x, at.y}, kStepPixelColour, 2);
    }
  }
  if (pinned_) {
    for (int side = 0; side < 2; ++side) {
      const std::optional<PixelProbe>& p = probes_[side];
      const std::shared_ptr<const Scene>& scene = probe_scenes_[side];
      if (!p || !scene) continue;
      std::vector<ScreenSegment> outline;
      if (p->edges && p->edges->prim != kNoPrim) {
        // The rasterizer's own triangle, as set up on the screen (a sphere's facet, a clipped piece).
        for (int i = 0; i < 3; ++i) outline.push_back({p->edges->screen[i], p->edges->screen[(i + 1) % 3]});
      } else {
        uint32_t prim = p->ray && p->ray->hit ? p->ray->prim : p->prim;
        if (prim != kNoPrim) outline_primitive(*scene, CameraFrame(scene->camera), prim, outline);
      }
      overlay_segments(panel, outline, side_colour(side));
    }
    std::vector<ScreenSegment> ticks = draw_pin(rects_[panel], pinned_->x, pinned_->y, kPinColour);
    overlays_[panel].segments.insert(overlays_[panel].segments.end(), ticks.begin(), ticks.end());
  }
  if (hover_ && hover_ != pinned_) overlay_box(panel, {hover_->x, hover_->y, hover_->x, hover_->y}, kHoverColour, 1);
}

}  // namespace rastray::viewer
