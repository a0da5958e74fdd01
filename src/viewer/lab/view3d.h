// The lab's 3D view: a perspective orbit camera (z up) projecting 3D points into the ImGui draw list, no GL.
// Left drag on empty space orbits, the wheel zooms; handles drag in the view plane through them.
#pragma once
#include <imgui.h>
#include <glm/glm.hpp>
#include <string>

#include "viewer/label_placer.h"

namespace rastray::viewer {

class View3d {
 public:
  void begin(const char* id, ImVec2 size, float ui_scale);
  void end();
  // Looks at `target` from `distance` away (the orbit angles kept).
  void look(const glm::dvec3& target, double distance);

  bool visible(const glm::dvec3& p) const;  // in front of the eye
  ImVec2 project(const glm::dvec3& p) const;
  // A point one drags in the view plane; true when it moved this frame.
  bool handle(const char* label, glm::dvec3& p, ImU32 colour);
  // A direction drawn as an arrow from `origin` with a handle at its tip (dir changes, origin does not).
  bool direction_handle(const char* label, const glm::dvec3& origin, glm::dvec3& dir, ImU32 colour);
  // A radius: a handle at centre + radius * along (along a unit vector); dragging sets the distance.
  bool radius_handle(const char* label, const glm::dvec3& centre, double& radius, const glm::dvec3& along,
                     ImU32 colour);

  void line(const glm::dvec3& a, const glm::dvec3& b, ImU32 colour, float thickness = 2) const;
  void dashed(const glm::dvec3& a, const glm::dvec3& b, ImU32 colour) const;
  void arrow(const glm::dvec3& from, const glm::dvec3& to, ImU32 colour) const;
  void marker(const glm::dvec3& p, ImU32 colour) const;  // a small cross
  void text(const glm::dvec3& p, const std::string& s, ImU32 colour) const;
  void triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, ImU32 edge, ImU32 fill) const;
  // The circle of `radius` about `centre` in the plane normal to `normal`.
  void circle(const glm::dvec3& centre, const glm::dvec3& normal, double radius, ImU32 colour) const;
  void sphere(const glm::dvec3& centre, double radius, ImU32 colour) const;  // three great circles
  void box(const glm::dvec3& lo, const glm::dvec3& hi, ImU32 colour) const;
  // A square patch of the plane through `centre` spanned by unit u, w (half-size `half`), filled faintly.
  void plane(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& w, double half, ImU32 colour) const;

  ImDrawList* draw_list() const { return draw_; }
  ImVec2 min() const { return min_; }
  ImVec2 size() const { return size_; }
  float ui_scale() const { return ui_scale_; }

  double yaw = 0.6, pitch = 0.42;  // radians: about z, and above the xy plane

 private:
  void axes() const;
  void basis();  // eye, right, up, forward from the angles
  double depth(const glm::dvec3& p) const { return glm::dot(p - eye_, forward_); }

  glm::dvec3 target_{0}, eye_{0}, right_{1, 0, 0}, up_{0, 0, 1}, forward_{0, 1, 0};
  double distance_ = 20, focal_ = 1;  // focal: pixels per unit at depth 1
  ImVec2 min_{0, 0}, size_{1, 1};
  float ui_scale_ = 1;
  ImDrawList* draw_ = nullptr;
  mutable LabelPlacer labels_;  // this frame's labels: none runs into another or off the view
  bool hovered_ = false, orbiting_ = false;
  int next_handle_ = 0, active_handle_ = -1, pick_ = -1;
  float pick_distance_ = 0;
};

}  // namespace rastray::viewer
