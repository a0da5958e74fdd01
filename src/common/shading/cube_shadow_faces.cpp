#include "common/shading/cube_shadow_faces.h"

#include <algorithm>
#include <string>

namespace rastray {

int shadow_map_size(const RenderOptions& options, const Camera& camera) {
  if (options.shadow_map_size > 0) return options.shadow_map_size;
  return std::clamp(std::max(camera.width, camera.height), 256, 2048);
}

namespace {
uint64_t shadow_map_bytes(uint64_t kept, uint64_t largest) {
  return bytes_plus(bytes_times(kept, sizeof(float)), bytes_times(largest, sizeof(double) + 4));
}
}  // namespace

bool shadow_maps_fit(const RenderOptions& options, uint64_t kept, uint64_t largest, uint64_t held) {
  return options.memory.allows(bytes_plus(shadow_map_bytes(kept, largest), held));
}

void check_shadow_map_memory(const RenderOptions& options, int size, size_t lights, uint64_t kept, uint64_t largest,
                             uint64_t held) {
  const uint64_t need = shadow_map_bytes(kept, largest);
  if (options.memory.allows(bytes_plus(need, held))) return;
  const std::string side = std::to_string(size);
  const std::string who = (options.shadow_map_size > 0 ? "--shadow-map-size " + side
                                                       : "shadow maps of " + side + " texels a side (automatic)") +
                          " with " + std::to_string(lights) + (lights == 1 ? " light" : " lights");
  options.memory.check(need, who, "of shadow maps", held);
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
