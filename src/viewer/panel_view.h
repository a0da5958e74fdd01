// An image panel on screen: a texture drawn at an integer position and a chosen scale (1:1 by default, so
// the window's pixels are the frame's pixels), the mouse over it in frame pixels, and drawing on top of it
// in frame pixel coordinates (outlines, the probed pixel).
#pragma once
#include <imgui.h>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/step/loop_cursor.h"

namespace rastray::viewer {

struct PanelRect {
  ImVec2 min{0, 0};  // top-left on screen, whole pixels
  int image_width = 0, image_height = 0;
  float scale = 1;  // screen pixels per frame pixel

  ImVec2 max() const { return ImVec2(min.x + image_width * scale, min.y + image_height * scale); }
  ImVec2 to_screen(const glm::dvec2& pixel) const {
    return ImVec2(min.x + float(pixel.x) * scale, min.y + float(pixel.y) * scale);
  }
  std::optional<glm::ivec2> pixel_at(ImVec2 screen) const;
};

struct PanelInput {
  std::optional<glm::ivec2> hover;  // the frame pixel under the mouse
  bool clicked = false;  // left button pressed and released without moving
  ImVec2 orbit{0, 0};  // left drag this frame, screen pixels
  ImVec2 pan{0, 0};  // right or middle drag (or shift + left) this frame
  float wheel = 0;
};

// Draws `texture` (image_width x image_height) at the cursor, scaled, and reads the mouse over it.
PanelInput image_panel(const char* id, ImTextureID texture, int image_width, int image_height, float scale,
                       PanelRect& rect);

// Overlays, clipped to the panel. Coordinates are frame pixels (pixel centres at +0.5).
void draw_segments(const PanelRect& rect, const std::vector<ScreenSegment>& segments, ImU32 colour, float thickness);
void draw_polygon(const PanelRect& rect, const glm::dvec2* points, int count, ImU32 colour, float thickness);
void draw_pixel_box(const PanelRect& rect, int x, int y, ImU32 colour, float thickness);
void draw_pixel_rect(const PanelRect& rect, const glm::ivec4& box, ImU32 colour,
                     float thickness);  // x0, y0, x1, y1 inclusive
// A crosshair around pixel (x, y) with a gap in the middle, so what is drawn at the pixel stays visible.
// Returns its four ticks in frame pixels (for the screenshot's overlay list).
std::vector<ScreenSegment> draw_pin(const PanelRect& rect, int x, int y, ImU32 colour);

}  // namespace rastray::viewer
