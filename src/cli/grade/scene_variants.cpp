#include "cli/grade/scene_variants.h"

#include "common/scene/camera.h"

namespace rastray::cli::grade {

namespace {

double eye_depth(const CameraFrame& cam, const glm::vec3& p) { return glm::dot(glm::dvec3(p) - cam.eye, cam.forward); }

}  // namespace

std::vector<uint32_t> back_facing_triangles(const Scene& scene) {
  const CameraFrame cam(scene.camera);
  std::vector<uint32_t> out;
  for (uint32_t t = 0; t < scene.triangles.size(); ++t) {
    const Triangle& tri = scene.triangles[t];
    const glm::dvec3 a(scene.positions[tri.v[0]]), b(scene.positions[tri.v[1]]), c(scene.positions[tri.v[2]]);
    // Counter-clockwise seen from the eye: the winding's normal points toward the eye.
    if (glm::dot(glm::cross(b - a, c - a), cam.eye - a) < 0) out.push_back(t);
  }
  return out;
}

std::vector<uint32_t> near_crossing_triangles(const Scene& scene) {
  const CameraFrame cam(scene.camera);
  std::vector<uint32_t> out;
  for (uint32_t t = 0; t < scene.triangles.size(); ++t) {
    int in_front = 0;
    for (uint32_t v : scene.triangles[t].v) in_front += eye_depth(cam, scene.positions[v]) >= cam.near_plane;
    if (in_front == 1 || in_front == 2) out.push_back(t);
  }
  return out;
}

Scene without_triangles(const Scene& scene, const std::vector<uint32_t>& removed) {
  Scene s = scene;
  if (removed.empty()) return s;
  const CameraFrame cam(scene.camera);
  // A small triangle one near distance behind the eye: every camera ray starts past the near plane, in front.
  const double d = cam.near_plane;
  const glm::dvec3 base = cam.eye - 2.0 * d * cam.forward;
  const uint32_t first = uint32_t(s.positions.size());
  s.positions.push_back(glm::vec3(base));
  s.positions.push_back(glm::vec3(base + d * cam.right));
  s.positions.push_back(glm::vec3(base + d * cam.up));
  for (int k = 0; k < 3; ++k) {
    if (!s.normals.empty()) s.normals.push_back(glm::vec3(-cam.forward));
    if (!s.uvs.empty()) s.uvs.push_back(glm::vec2(0));
  }
  for (uint32_t t : removed)
    for (uint32_t k = 0; k < 3; ++k) s.triangles[t].v[k] = first + k;
  return s;
}

Scene with_near_plane_scaled(const Scene& scene, double fraction) {
  Scene s = scene;
  s.camera.near_plane *= fraction;
  return s;
}

}  // namespace rastray::cli::grade
