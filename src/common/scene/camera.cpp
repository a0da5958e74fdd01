#include "common/scene/camera.h"

#include <cmath>

namespace rastray {

CameraFrame::CameraFrame(const Camera& c)
    : eye(c.eye), width(c.width), height(c.height), near_plane(c.near_plane), far_plane(c.far_plane) {
  forward = glm::normalize(c.target - c.eye);
  right = glm::normalize(glm::cross(forward, c.up));
  up = glm::cross(right, forward);
  tan_half_fovy = std::tan(glm::radians(c.fovy_deg) * 0.5);
  aspect = double(c.width) / double(c.height);
}

glm::dvec3 CameraFrame::direction(double px, double py) const {
  // Normalized device coordinates in [-1, 1], y up.
  double ndc_x = 2.0 * px / width - 1.0;
  double ndc_y = 1.0 - 2.0 * py / height;
  return forward + right * (ndc_x * tan_half_fovy * aspect) + up * (ndc_y * tan_half_fovy);
}

}  // namespace rastray
