#include "common/shading/cube_shadow_faces.h"

#include <algorithm>

namespace rastray {

int shadow_map_size(const RenderOptions& options, const Camera& camera) {
  if (options.shadow_map_size > 0) return options.shadow_map_size;
  return std::clamp(std::max(camera.width, camera.height), 256, 2048);
}

CameraFrame cube_face_camera(const glm::dvec3& light, int face, int size, double near_plane, double far_plane) {
  static constexpr double kAxes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  glm::dvec3 axis(kAxes[face][0], kAxes[face][1], kAxes[face][2]);
  Camera c;
  c.eye = light;
  c.target = light + axis;
  c.up = face == 2 || face == 3 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);  // up must not be the axis
  c.fovy_deg = 90.0;
  c.width = c.height = size;
  c.near_plane = near_plane;
  c.far_plane = far_plane;
  return CameraFrame(c);
}

}  // namespace rastray
