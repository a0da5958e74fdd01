#include "viewer/lab/view3d.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/geometry/axis_frame.h"

namespace rastray::viewer {

namespace {
constexpr double kFieldOfView = 0.7;  // radians, vertical
constexpr double kOrbitPerPixel = 0.01;  // radians of yaw or pitch per dragged pixel
}  // namespace

void View3d::look(const glm::dvec3& target, double distance) {
  target_ = target;
  distance_ = distance;
}

void View3d::basis() {
  forward_ = -glm::dvec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  eye_ = target_ - distance_ * forward_;
  right_ = glm::normalize(glm::cross(forward_, glm::dvec3(0, 0, 1)));
  up_ = glm::cross(right_, forward_);
}

void View3d::begin(const char* id, ImVec2 size, float ui_scale) {
  ui_scale_ = ui_scale;
  min_ = ImGui::GetCursorScreenPos();
  size_ = ImVec2(std::max(size.x, 50.0f), std::max(size.y, 50.0f));
  ImGui::InvisibleButton(id, size_);
  hovered_ = ImGui::IsItemHovered();
  const ImGuiIO& io = ImGui::GetIO();
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    active_handle_ = -1;
    orbiting_ = false;
  }
  if (orbiting_) {
    yaw -= io.MouseDelta.x * kOrbitPerPixel;
    pitch = std::clamp(pitch + io.MouseDelta.y * kOrbitPerPixel, -1.5, 1.5);
  }
  if (hovered_ && io.MouseWheel != 0) distance_ *= std::pow(0.87, double(io.MouseWheel));
  basis();
  focal_ = size_.y / (2 * std::tan(kFieldOfView / 2));
  draw_ = ImGui::GetWindowDrawList();
  draw_->PushClipRect(min_, ImVec2(min_.x + size_.x, min_.y + size_.y), true);
  draw_->AddRectFilled(min_, ImVec2(min_.x + size_.x, min_.y + size_.y), IM_COL32(22, 24, 30, 255));
  labels_.reset(min_, ImVec2(min_.x + size_.x, min_.y + size_.y));
  axes();
  next_handle_ = 0;
  pick_ = -1;
}

void View3d::end() {
  if (pick_ >= 0)
    active_handle_ = pick_;
  else if (hovered_ && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && active_handle_ < 0)
    orbiting_ = true;
  draw_->PopClipRect();
}

bool View3d::visible(const glm::dvec3& p) const { return depth(p) > 1e-3 * distance_; }

ImVec2 View3d::project(const glm::dvec3& p) const {
  glm::dvec3 v = p - eye_;
  double z = std::max(glm::dot(v, forward_), 1e-3 * distance_);
  return ImVec2(min_.x + size_.x * 0.5f + float(glm::dot(v, right_) * focal_ / z),
                min_.y + size_.y * 0.5f - float(glm::dot(v, up_) * focal_ / z));
}

void View3d::axes() const {
  const double len = 0.25 * distance_;
  const ImU32 colours[] = {IM_COL32(200, 80, 80, 200), IM_COL32(80, 190, 80, 200), IM_COL32(90, 120, 230, 200)};
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 e(0);
    e[i] = len;
    line(glm::dvec3(0), e, colours[i], 1.5f);
    text(e, names[i], colours[i]);
  }
}

bool View3d::handle(const char* label, glm::dvec3& p, ImU32 colour) {
  const int index = next_handle_++;
  if (!visible(p)) return false;
  const float radius = 7 * ui_scale_;
  ImVec2 s = project(p);
  const ImGuiIO& io = ImGui::GetIO();
  float distance = std::hypot(io.MousePos.x - s.x, io.MousePos.y - s.y);
  bool near = hovered_ && distance <= radius * 1.8f;
  if (near && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && (pick_ < 0 || distance < pick_distance_)) {
    pick_ = index;
    pick_distance_ = distance;
  }
  bool moved = false;
  if (index == active_handle_ && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    double scale = depth(p) / focal_;  // world units per pixel at the handle's depth
    p += (right_ * double(io.MouseDelta.x) - up_ * double(io.MouseDelta.y)) * scale;
    moved = true;
    s = project(p);
  }
  bool lit = near || index == active_handle_;
  draw_->AddCircleFilled(s, radius * (lit ? 1.25f : 1.0f), colour);
  draw_->AddCircle(s, radius * (lit ? 1.25f : 1.0f), IM_COL32(255, 255, 255, 230), 0, 1.5f);
  draw_->AddText(labels_.place(ImVec2(s.x + radius + 3, s.y - radius - ImGui::GetFontSize() * 0.6f), label),
                 IM_COL32(235, 235, 235, 255), label);
  return moved;
}

bool View3d::direction_handle(const char* label, const glm::dvec3& origin, glm::dvec3& dir, ImU32 colour) {
  arrow(origin, origin + dir, colour);
  glm::dvec3 tip = origin + dir;
  if (!handle(label, tip, colour)) return false;
  dir = tip - origin;
  return true;
}

bool View3d::radius_handle(const char* label, const glm::dvec3& centre, double& radius, const glm::dvec3& along,
                           ImU32 colour) {
  glm::dvec3 rim = centre + radius * along;
  if (!handle(label, rim, colour)) return false;
  radius = glm::length(rim - centre);
  return true;
}

void View3d::line(const glm::dvec3& a, const glm::dvec3& b, ImU32 colour, float thickness) const {
  if (!visible(a) && !visible(b)) return;
  glm::dvec3 pa = a, pb = b;
  double da = depth(a), db = depth(b), near = 1e-3 * distance_;
  if (da < near) pa = a + (b - a) * ((near - da) / (db - da));  // clip to the near plane
  if (db < near) pb = b + (a - b) * ((near - db) / (da - db));
  draw_->AddLine(project(pa), project(pb), colour, thickness * ui_scale_);
}

void View3d::dashed(const glm::dvec3& a, const glm::dvec3& b, ImU32 colour) const {
  constexpr int kDashes = 24;
  for (int i = 0; i < kDashes; i += 2)
    line(a + (b - a) * (double(i) / kDashes), a + (b - a) * (double(i + 1) / kDashes), colour, 1.5f);
}

void View3d::arrow(const glm::dvec3& from, const glm::dvec3& to, ImU32 colour) const {
  line(from, to, colour, 2.5f);
  if (!visible(from) || !visible(to)) return;
  ImVec2 a = project(from), b = project(to);
  float dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  if (len < 1) return;
  dx /= len;
  dy /= len;
  float head = 11 * ui_scale_;
  draw_->AddTriangleFilled(b, ImVec2(b.x - head * dx - head * 0.5f * dy, b.y - head * dy + head * 0.5f * dx),
                           ImVec2(b.x - head * dx + head * 0.5f * dy, b.y - head * dy - head * 0.5f * dx), colour);
}

void View3d::marker(const glm::dvec3& p, ImU32 colour) const {
  if (!visible(p)) return;
  ImVec2 s = project(p);
  float r = 6 * ui_scale_;
  draw_->AddLine(ImVec2(s.x - r, s.y - r), ImVec2(s.x + r, s.y + r), colour, 2.5f * ui_scale_);
  draw_->AddLine(ImVec2(s.x - r, s.y + r), ImVec2(s.x + r, s.y - r), colour, 2.5f * ui_scale_);
}

void View3d::text(const glm::dvec3& p, const std::string& s, ImU32 colour) const {
  if (!visible(p)) return;
  ImVec2 at = project(p);
  draw_->AddText(labels_.place(ImVec2(at.x + 4, at.y + 2), s.c_str()), colour, s.c_str());
}

void View3d::triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, ImU32 edge, ImU32 fill) const {
  if (visible(a) && visible(b) && visible(c)) draw_->AddTriangleFilled(project(a), project(b), project(c), fill);
  line(a, b, edge, 2.5f);
  line(b, c, edge, 2.5f);
  line(c, a, edge, 2.5f);
}

void View3d::circle(const glm::dvec3& centre, const glm::dvec3& normal, double radius, ImU32 colour) const {
  glm::dvec3 n = glm::normalize(normal);
  const auto [u, w] = geometry::axis_frame(n);
  constexpr int kSegments = 64;
  for (int i = 0; i < kSegments; ++i) {
    double a0 = 2 * std::numbers::pi * i / kSegments, a1 = 2 * std::numbers::pi * (i + 1) / kSegments;
    line(centre + radius * (std::cos(a0) * u + std::sin(a0) * w),
         centre + radius * (std::cos(a1) * u + std::sin(a1) * w), colour, 1.5f);
  }
}

void View3d::sphere(const glm::dvec3& centre, double radius, ImU32 colour) const {
  circle(centre, {0, 0, 1}, radius, colour);
  circle(centre, {1, 0, 0}, radius, colour);
  circle(centre, {0, 1, 0}, radius, colour);
  circle(centre, -forward_, radius, colour);  // roughly the silhouette
}

void View3d::box(const glm::dvec3& lo, const glm::dvec3& hi, ImU32 colour) const {
  auto corner = [&](int i) { return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) line(corner(i), corner(i | bit), colour, 2);
}

void View3d::plane(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& w, double half,
                   ImU32 colour) const {
  glm::dvec3 c[4] = {centre + half * (-u - w), centre + half * (u - w), centre + half * (u + w),
                     centre + half * (-u + w)};
  for (const auto& p : c)
    if (!visible(p)) return;
  ImVec2 s[4] = {project(c[0]), project(c[1]), project(c[2]), project(c[3])};
  draw_->AddConvexPolyFilled(s, 4, (colour & 0x00FFFFFF) | (40u << 24));
  for (int i = 0; i < 4; ++i) draw_->AddLine(s[i], s[(i + 1) % 4], (colour & 0x00FFFFFF) | (140u << 24), 1.0f);
}

}  // namespace rastray::viewer
