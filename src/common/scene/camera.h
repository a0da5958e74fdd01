// A pinhole camera: right-handed, looking down -z in eye space, pixel centres at (x+0.5, y+0.5), y down.
#pragma once
#include <glm/glm.hpp>

namespace rastray {

struct Camera {
  glm::dvec3 eye{0, 0, 5};
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fovy_deg = 45.0;
  int width = 640;
  int height = 480;
  double near_plane = 0.1;
  double far_plane = 100.0;
};

// The camera's orthonormal frame and the pixel-to-ray mapping, in double.
struct CameraFrame {
  glm::dvec3 eye, right, up, forward;  // forward = -z of eye space
  double tan_half_fovy = 1, aspect = 1;
  int width = 1, height = 1;
  double near_plane = 0.1, far_plane = 100;

  CameraFrame() : CameraFrame(Camera{}) {}
  explicit CameraFrame(const Camera& c);
  // Direction (not normalized) through image point (px, py); the image plane is at distance 1.
  glm::dvec3 direction(double px, double py) const;
  // Direction through the centre of pixel (x, y).
  glm::dvec3 pixel_direction(int x, int y) const { return direction(x + 0.5, y + 0.5); }
  // Eye-space depth (distance along the view axis) of a world point.
  double depth_of(const glm::dvec3& p) const { return glm::dot(p - eye, forward); }
  // World to eye space (x right, y up, z toward the viewer).
  glm::dvec3 to_eye(const glm::dvec3& p) const {
    glm::dvec3 d = p - eye;
    return {glm::dot(d, right), glm::dot(d, up), -glm::dot(d, forward)};
  }
};

}  // namespace rastray
