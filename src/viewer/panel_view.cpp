#include "viewer/panel_view.h"

#include <algorithm>
#include <cmath>

namespace rastray::viewer {

std::optional<glm::ivec2> PanelRect::pixel_at(ImVec2 screen) const {
  if (scale <= 0) return std::nullopt;
  int x = int(std::floor((screen.x - min.x) / scale)), y = int(std::floor((screen.y - min.y) / scale));
  if (x < 0 || y < 0 || x >= image_width || y >= image_height) return std::nullopt;
  return glm::ivec2(x, y);
}

PanelInput image_panel(const char* id, ImTextureID texture, int image_width, int image_height, float scale,
                       PanelRect& rect) {
  PanelInput in;
  ImVec2 cursor = ImGui::GetCursorScreenPos();
  // Whole pixels, so that at scale 1 each frame pixel lands on exactly one window pixel.
  rect.min = ImVec2(std::floor(cursor.x), std::floor(cursor.y));
  rect.image_width = image_width;
  rect.image_height = image_height;
  rect.scale = scale;
  ImVec2 size(std::round(image_width * scale), std::round(image_height * scale));
  ImGui::SetCursorScreenPos(rect.min);
  ImGui::InvisibleButton(
      id, ImVec2(std::max(size.x, 1.0f), std::max(size.y, 1.0f)),
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (texture)
    draw->AddImage(texture, rect.min, ImVec2(rect.min.x + size.x, rect.min.y + size.y));
  else
    draw->AddRectFilled(rect.min, ImVec2(rect.min.x + size.x, rect.min.y + size.y), IM_COL32(30, 30, 34, 255));

  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered()) {
    in.hover = rect.pixel_at(io.MousePos);
    in.wheel = io.MouseWheel;
  }
  if (ImGui::IsItemActive()) {
    bool shift = io.KeyShift;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) (shift ? in.pan : in.orbit) = io.MouseDelta;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 2.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 2.0f))
      in.pan = io.MouseDelta;
  }
  if (ImGui::IsItemDeactivated() && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
    in.clicked = d.x * d.x + d.y * d.y < 9.0f;
    if (in.clicked) in.hover = rect.pixel_at(io.MousePos);
  }
  return in;
}

namespace {
struct Clip {
  explicit Clip(const PanelRect& r) { ImGui::GetWindowDrawList()->PushClipRect(r.min, r.max(), true); }
  ~Clip() { ImGui::GetWindowDrawList()->PopClipRect(); }
};
}  // namespace

void draw_segments(const PanelRect& rect, const std::vector<ScreenSegment>& segments, ImU32 colour, float thickness) {
  Clip clip(rect);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const ScreenSegment& s : segments) draw->AddLine(rect.to_screen(s.a), rect.to_screen(s.b), colour, thickness);
}

void draw_polygon(const PanelRect& rect, const glm::dvec2* points, int count, ImU32 colour, float thickness) {
  Clip clip(rect);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int i = 0; i < count; ++i)
    draw->AddLine(rect.to_screen(points[i]), rect.to_screen(points[(i + 1) % count]), colour, thickness);
}

void draw_pixel_rect(const PanelRect& rect, const glm::ivec4& box, ImU32 colour, float thickness) {
  Clip clip(rect);
  // At least a few screen pixels across, so a single frame pixel shows when the panel is scaled down.
  ImVec2 a = rect.to_screen({double(box[0]), double(box[1])}),
         b = rect.to_screen({double(box[2] + 1), double(box[3] + 1)});
  const float min_size = 5;
  if (b.x - a.x < min_size) {
    float c = 0.5f * (a.x + b.x);
    a.x = c - min_size / 2;
    b.x = c + min_size / 2;
  }
  if (b.y - a.y < min_size) {
    float c = 0.5f * (a.y + b.y);
    a.y = c - min_size / 2;
    b.y = c + min_size / 2;
  }
  ImGui::GetWindowDrawList()->AddRect(ImVec2(a.x - 1, a.y - 1), ImVec2(b.x + 1, b.y + 1), colour, 0, 0, thickness);
}

std::vector<ScreenSegment> draw_pin(const PanelRect& rect, int x, int y, ImU32 colour) {
  Clip clip(rect);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const glm::dvec2 centre(x + 0.5, y + 0.5);
  const double gap = (0.5 * rect.scale + 4) / rect.scale, length = 10 / rect.scale;  // frame pixels
  const glm::dvec2 dirs[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<ScreenSegment> ticks;
  for (const glm::dvec2& d : dirs) ticks.push_back({centre + d * gap, centre + d * (gap + length)});
  for (const ScreenSegment& t : ticks)
    draw->AddLine(rect.to_screen(t.a), rect.to_screen(t.b), IM_COL32(0, 0, 0, 200), 4);
  for (const ScreenSegment& t : ticks) draw->AddLine(rect.to_screen(t.a), rect.to_screen(t.b), colour, 2);
  return ticks;
}

void draw_pixel_box(const PanelRect& rect, int x, int y, ImU32 colour, float thickness) {
  draw_pixel_rect(rect, {x, y, x, y}, colour, thickness);
}

}  // namespace rastray::viewer
