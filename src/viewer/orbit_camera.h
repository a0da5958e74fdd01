// Camera control with the mouse: orbit about the target, pan in the image plane, zoom (dolly) toward the
// target. Works on a copy of the scene's camera; the scene's own camera is the home position.
#pragma once
#include "common/scene/camera.h"

namespace rastray::viewer {

class OrbitCamera {
 public:
  OrbitCamera() = default;
  explicit OrbitCamera(const Camera& home) { reset(home); }

  void reset(const Camera& home);
  // Drag by (dx, dy) pixels of a panel that shows the frame at `height` pixels: orbit turns 180 degrees
  // across the panel's height; pan moves the point at the target's depth with the mouse.
  void orbit(double dx, double dy, double panel_height);
  void pan(double dx, double dy, double panel_height);
  // Mouse-wheel clicks: positive moves toward the target (each click 15% of the distance).
  void zoom(double clicks);

  const Camera& camera() const { return camera_; }
  bool moved() const { return moved_; }  // differs from home
  double distance() const;

 private:
  void keep_clip_planes();  // near and far follow the distance so the scene stays between them

  Camera camera_, home_;
  double home_distance_ = 1;
  bool moved_ = false;
};

}  // namespace rastray::viewer
