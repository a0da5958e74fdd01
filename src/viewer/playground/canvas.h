// The playground's drawing surface: world coordinates (x right, y up, as on a blackboard) mapped onto a
// screen rectangle, a grid with labelled axes, and points one drags with the mouse.
#pragma once
#include <imgui.h>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "viewer/label_placer.h"

namespace rastray::viewer {

class Canvas {
 public:
  // Starts the canvas at the cursor, `size` on screen, showing at least [-extent, extent] on both axes.
  void begin(const char* id, ImVec2 size, double extent, float ui_scale);
  void end();

  ImVec2 to_screen(const glm::dvec2& p) const;
  glm::dvec2 to_world(ImVec2 s) const;

  // A point one can drag; true when it moved this frame. Snapping puts it on the 0.5 grid (exact
  // degenerate cases: collinear points, touching shapes).
  bool handle(const char* label, glm::dvec2& p, ImU32 colour);
  bool snap = true;

  void line(const glm::dvec2& a, const glm::dvec2& b, ImU32 colour, float thickness = 2) const;
  // The whole line through a and b, across the canvas, thin (supporting lines).
  void infinite_line(const glm::dvec2& a, const glm::dvec2& b, ImU32 colour) const;
  void arrow(const glm::dvec2& from, const glm::dvec2& to, ImU32 colour) const;
  void polygon(const std::vector<glm::dvec2>& points, ImU32 colour, float thickness = 2) const;
  void fill_convex(const std::vector<glm::dvec2>& points, ImU32 colour) const;
  void circle(const glm::dvec2& centre, double radius, ImU32 colour, float thickness = 2) const;
  void fill_circle(const glm::dvec2& centre, double radius, ImU32 colour) const;
  void rect(const glm::dvec2& lo, const glm::dvec2& hi, ImU32 colour, bool filled, float thickness = 2) const;
  void marker(const glm::dvec2& p, ImU32 colour) const;  // a small cross
  void text(const glm::dvec2& p, const std::string& s, ImU32 colour) const;

 private:
  void grid() const;

  ImVec2 min_{0, 0}, size_{1, 1};
  glm::dvec2 centre_{0, 0};
  double pixels_per_unit_ = 1;
  float ui_scale_ = 1;
  ImDrawList* draw_ = nullptr;
  mutable LabelPlacer labels_;  // this frame's labels: none runs into another or off the canvas
  bool hovered_ = false;
  int next_handle_ = 0;  // handles are numbered in the order they are drawn, frame after frame
  int active_handle_ = -1;  // the one being dragged
  int pick_ = -1;  // this frame's nearest handle under a fresh click
  float pick_distance_ = 0;
};

}  // namespace rastray::viewer
