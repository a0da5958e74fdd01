#include "glref/gl_depth.h"

#include <cmath>

namespace rastray::glref {

glm::dmat4 view_matrix(const CameraFrame& cam) {
  glm::dmat4 m(1.0);  // glm is column-major: m[column][row]
  const glm::dvec3 rows[3] = {cam.right, cam.up, -cam.forward};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
    m[3][r] = -glm::dot(rows[r], cam.eye);
  }
  return m;
}

glm::dmat4 projection_matrix(const CameraFrame& cam) {
  double n = cam.near_plane, f = cam.far_plane;
  glm::dmat4 p(0.0);
  p[0][0] = 1.0 / (cam.tan_half_fovy * cam.aspect);
  p[1][1] = -1.0 / cam.tan_half_fovy;
  // z_clip = f (z - n) / (f - n) with z = -z_eye; w_clip = -z_eye.
  p[2][2] = -f / (f - n);
  p[3][2] = -f * n / (f - n);
  p[2][3] = -1.0;
  return p;
}

glm::dmat4 reversed_projection(const CameraFrame& face) {
  glm::dmat4 p(0.0);
  p[0][0] = 1.0 / (face.tan_half_fovy * face.aspect);
  p[1][1] = -1.0 / face.tan_half_fovy;
  p[3][2] = face.near_plane;  // z_clip = n
  p[2][3] = -1.0;  // w_clip = -z_eye
  return p;
}

double window_depth(double z, double n, double f) { return f * (z - n) / (z * (f - n)); }

double eye_depth(double d, double n, double f) { return n * f / (f - d * (f - n)); }

double depth_step(double z, double n, double f) {
  float d = float(window_depth(z, n, f));
  float next = std::nextafter(d, 2.0f);
  return eye_depth(next, n, f) - eye_depth(d, n, f);
}

}  // namespace rastray::glref
