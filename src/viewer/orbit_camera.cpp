#include "viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rastray::viewer {

namespace {
// Rodrigues' rotation of v about the unit axis k by angle a.
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& k, double a) {
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1 - std::cos(a));
}
}  // namespace

void OrbitCamera::reset(const Camera& home) {
  home_ = camera_ = home;
  home_distance_ = std::max(glm::length(home.eye - home.target), 1e-9);
  moved_ = false;
}

double OrbitCamera::distance() const { return glm::length(camera_.eye - camera_.target); }

void OrbitCamera::orbit(double dx, double dy, double panel_height) {
  const double per_pixel = std::numbers::pi / std::max(panel_height, 1.0);
  glm::dvec3 up = glm::normalize(camera_.up);
  glm::dvec3 offset = camera_.eye - camera_.target;  // target -> eye
  // Yaw about the up axis: dragging right turns the scene right (the eye goes left).
  offset = rotate(offset, up, -dx * per_pixel);
  // Pitch about the camera's right axis, stopping short of the poles so up never flips.
  glm::dvec3 right = glm::cross(-offset, up);
  if (glm::length(right) > 1e-12) {
    right = glm::normalize(right);
    // Dragging down lifts the eye (the scene is grabbed and tipped toward the viewer). A positive turn
    // about `right` lowers the eye, adding to its angle from up, which stays within [1, 179] degrees.
    double angle_from_up = std::acos(std::clamp(glm::dot(glm::normalize(offset), up), -1.0, 1.0));
    const double limit = std::numbers::pi / 180.0;
    double pitch = std::clamp(-dy * per_pixel, limit - angle_from_up, std::numbers::pi - limit - angle_from_up);
    offset = rotate(offset, right, pitch);
  }
  camera_.eye = camera_.target + offset;
  moved_ = true;
}

void OrbitCamera::pan(double dx, double dy, double panel_height) {
  glm::dvec3 forward = glm::normalize(camera_.target - camera_.eye);
  glm::dvec3 right = glm::normalize(glm::cross(forward, camera_.up));
  glm::dvec3 up = glm::cross(right, forward);
  // The image plane at the target's distance spans 2 d tan(fovy/2) over the panel's height.
  double world_per_pixel =
      2.0 * distance() * std::tan(camera_.fovy_deg * std::numbers::pi / 360.0) / std::max(panel_height, 1.0);
  glm::dvec3 move = (-dx * right + dy * up) * world_per_pixel;  // the scene follows the mouse
  camera_.eye += move;
  camera_.target += move;
  moved_ = true;
}

void OrbitCamera::zoom(double clicks) {
  double d = distance() * std::pow(0.85, clicks);
  d = std::clamp(d, home_distance_ * 1e-3, home_distance_ * 1e3);
  camera_.eye = camera_.target + glm::normalize(camera_.eye - camera_.target) * d;
  keep_clip_planes();
  moved_ = true;
}

void OrbitCamera::keep_clip_planes() {
  double shift = distance() - home_distance_;  // > 0: farther than home
  camera_.near_plane = std::max(home_.near_plane * 1e-2, home_.near_plane + std::min(shift, 0.0));
  camera_.far_plane = home_.far_plane + std::max(shift, 0.0);
}

}  // namespace rastray::viewer
