#include "viewer/playground/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rastray::viewer {

void Canvas::begin(const char* id, ImVec2 size, double extent, float ui_scale) {
  ui_scale_ = ui_scale;
  min_ = ImGui::GetCursorScreenPos();
  size_ = ImVec2(std::max(size.x, 50.0f), std::max(size.y, 50.0f));
  pixels_per_unit_ = std::min(size_.x, size_.y) / (2 * extent);
  ImGui::InvisibleButton(id, size_);
  hovered_ = ImGui::IsItemHovered();
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) active_handle_ = -1;
  draw_ = ImGui::GetWindowDrawList();
  draw_->PushClipRect(min_, ImVec2(min_.x + size_.x, min_.y + size_.y), true);
  draw_->AddRectFilled(min_, ImVec2(min_.x + size_.x, min_.y + size_.y), IM_COL32(22, 24, 30, 255));
  labels_.reset(min_, ImVec2(min_.x + size_.x, min_.y + size_.y));
  grid();
  next_handle_ = 0;
  pick_ = -1;
}

void Canvas::end() {
  if (pick_ >= 0) active_handle_ = pick_;
  draw_->PopClipRect();
}

ImVec2 Canvas::to_screen(const glm::dvec2& p) const {
  return ImVec2(min_.x + size_.x * 0.5f + float((p.x - centre_.x) * pixels_per_unit_),
                min_.y + size_.y * 0.5f - float((p.y - centre_.y) * pixels_per_unit_));
}

glm::dvec2 Canvas::to_world(ImVec2 s) const {
  return {centre_.x + (s.x - min_.x - size_.x * 0.5) / pixels_per_unit_,
          centre_.y - (s.y - min_.y - size_.y * 0.5) / pixels_per_unit_};
}

// The grid lines every unit, the axes through the origin; the even units labelled along the bottom and the
// left edges (away from the figure, which is mostly near the middle).
void Canvas::grid() const {
  glm::dvec2 lo = to_world(ImVec2(min_.x, min_.y + size_.y)), hi = to_world(ImVec2(min_.x + size_.x, min_.y));
  const ImU32 label = IM_COL32(120, 120, 135, 255);
  const float line_h = ImGui::GetTextLineHeight();
  char buf[8];
  for (int i = int(std::floor(lo.x)); i <= int(std::ceil(hi.x)); ++i) {
    ImU32 c = i == 0 ? IM_COL32(120, 120, 135, 255) : IM_COL32(45, 48, 58, 255);
    draw_->AddLine(to_screen({double(i), lo.y}), to_screen({double(i), hi.y}), c, i == 0 ? 1.5f : 1.0f);
    const float x = to_screen({double(i), 0.0}).x;
    if (i % 2 != 0 || x < min_.x + 2 || x > min_.x + size_.x - 30 * ui_scale_) continue;
    std::snprintf(buf, sizeof buf, "%d", i);
    draw_->AddText(labels_.place(ImVec2(x + 2, min_.y + size_.y - line_h - 2), buf), label, buf);
  }
  for (int j = int(std::floor(lo.y)); j <= int(std::ceil(hi.y)); ++j) {
    ImU32 c = j == 0 ? IM_COL32(120, 120, 135, 255) : IM_COL32(45, 48, 58, 255);
    draw_->AddLine(to_screen({lo.x, double(j)}), to_screen({hi.x, double(j)}), c, j == 0 ? 1.5f : 1.0f);
    const float y = to_screen({0.0, double(j)}).y;
    if (j % 2 != 0 || y < min_.y + 30 * ui_scale_ || y > min_.y + size_.y - 2 * line_h) continue;
    std::snprintf(buf, sizeof buf, "%d", j);
    draw_->AddText(labels_.place(ImVec2(min_.x + 3, y - line_h), buf), label, buf);
  }
  const ImVec2 o = to_screen({0, 0});
  draw_->AddText(labels_.place(ImVec2(min_.x + size_.x - ImGui::CalcTextSize("x").x - 6, o.y + 2), "x"),
                 IM_COL32(160, 160, 175, 255), "x");
  draw_->AddText(labels_.place(ImVec2(o.x + 6, min_.y + 4), "y"), IM_COL32(160, 160, 175, 255), "y");
}

bool Canvas::handle(const char* label, glm::dvec2& p, ImU32 colour) {
  const int index = next_handle_++;
  const float radius = 7 * ui_scale_;
  ImVec2 s = to_screen(p);
  ImVec2 mouse = ImGui::GetIO().MousePos;
  float distance = std::hypot(mouse.x - s.x, mouse.y - s.y);
  bool near = hovered_ && distance <= radius * 1.8f;
  if (near && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && (pick_ < 0 || distance < pick_distance_)) {
    pick_ = index;
    pick_distance_ = distance;
  }
  bool moved = false;
  if (index == active_handle_ && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    glm::dvec2 w = to_world(mouse);
    if (snap) w = glm::round(w * 2.0) / 2.0;
    if (w != p) {
      p = w;
      moved = true;
    }
    s = to_screen(p);
  }
  bool lit = near || index == active_handle_;
  draw_->AddCircleFilled(s, radius * (lit ? 1.25f : 1.0f), colour);
  draw_->AddCircle(s, radius * (lit ? 1.25f : 1.0f), IM_COL32(255, 255, 255, 230), 0, 1.5f);
  draw_->AddText(labels_.place(ImVec2(s.x + radius + 3, s.y - radius - ImGui::GetFontSize() * 0.6f), label),
                 IM_COL32(235, 235, 235, 255), label);
  return moved;
}

void Canvas::line(const glm::dvec2& a, const glm::dvec2& b, ImU32 colour, float thickness) const {
  draw_->AddLine(to_screen(a), to_screen(b), colour, thickness * ui_scale_);
}

void Canvas::infinite_line(const glm::dvec2& a, const glm::dvec2& b, ImU32 colour) const {
  glm::dvec2 d = b - a;
  if (glm::length(d) == 0) return;
  d = glm::normalize(d) * (std::max(size_.x, size_.y) / pixels_per_unit_ * 2);
  draw_->AddLine(to_screen(a - d), to_screen(a + d), colour, 1.0f);
}

void Canvas::arrow(const glm::dvec2& from, const glm::dvec2& to, ImU32 colour) const {
  ImVec2 a = to_screen(from), b = to_screen(to);
  draw_->AddLine(a, b, colour, 2 * ui_scale_);
  float dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  if (len < 1) return;
  dx /= len;
  dy /= len;
  float head = 10 * ui_scale_;
  draw_->AddTriangleFilled(b, ImVec2(b.x - head * dx - head * 0.5f * dy, b.y - head * dy + head * 0.5f * dx),
                           ImVec2(b.x - head * dx + head * 0.5f * dy, b.y - head * dy - head * 0.5f * dx), colour);
}

void Canvas::polygon(const std::vector<glm::dvec2>& points, ImU32 colour, float thickness) const {
  for (size_t i = 0; i < points.size(); ++i) line(points[i], points[(i + 1) % points.size()], colour, thickness);
}

void Canvas::fill_convex(const std::vector<glm::dvec2>& points, ImU32 colour) const {
  std::vector<ImVec2> s;
  for (const auto& p : points) s.push_back(to_screen(p));
  if (s.size() >= 3) draw_->AddConvexPolyFilled(s.data(), int(s.size()), colour);
}

void Canvas::circle(const glm::dvec2& centre, double radius, ImU32 colour, float thickness) const {
  draw_->AddCircle(to_screen(centre), float(radius * pixels_per_unit_), colour, 96, thickness * ui_scale_);
}

void Canvas::fill_circle(const glm::dvec2& centre, double radius, ImU32 colour) const {
  draw_->AddCircleFilled(to_screen(centre), float(radius * pixels_per_unit_), colour, 96);
}

void Canvas::rect(const glm::dvec2& lo, const glm::dvec2& hi, ImU32 colour, bool filled, float thickness) const {
  ImVec2 a = to_screen({lo.x, hi.y}), b = to_screen({hi.x, lo.y});
  if (filled)
    draw_->AddRectFilled(a, b, colour);
  else
    draw_->AddRect(a, b, colour, 0, 0, thickness * ui_scale_);
}

void Canvas::marker(const glm::dvec2& p, ImU32 colour) const {
  ImVec2 s = to_screen(p);
  float r = 6 * ui_scale_;
  draw_->AddLine(ImVec2(s.x - r, s.y - r), ImVec2(s.x + r, s.y + r), colour, 2.5f * ui_scale_);
  draw_->AddLine(ImVec2(s.x - r, s.y + r), ImVec2(s.x + r, s.y - r), colour, 2.5f * ui_scale_);
}

void Canvas::text(const glm::dvec2& p, const std::string& s, ImU32 colour) const {
  draw_->AddText(labels_.place(to_screen(p), s.c_str()), colour, s.c_str());
}

}  // namespace rastray::viewer
