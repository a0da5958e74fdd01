#include "common/shading/surface.h"

#include <cmath>
#include <numbers>

namespace rastray {

namespace {
// Flip both normals toward the viewer: the scenes are not assumed consistently wound.
void face_viewer(SurfaceHit& h, const glm::dvec3& eye) {
  glm::vec3 to_eye = glm::vec3(eye) - h.position;
  if (glm::dot(h.geometric_normal, to_eye) < 0) h.geometric_normal = -h.geometric_normal;
  if (glm::dot(h.normal, h.geometric_normal) < 0) h.normal = -h.normal;
}
}  // namespace

SurfaceHit triangle_surface(const Scene& scene, uint32_t tri, glm::dvec2 bary, const glm::dvec3& eye) {
  const Triangle& t = scene.triangles[tri];
  SurfaceHit h;
  h.prim = tri;
  h.bary = bary;
  h.material = t.material;
  double b0 = 1.0 - bary.x - bary.y;
  glm::dvec3 p0 = scene.positions[t.v[0]], p1 = scene.positions[t.v[1]], p2 = scene.positions[t.v[2]];
  glm::dvec3 p = b0 * p0 + bary.x * p1 + bary.y * p2;  // P = b0 P0 + b1 P1 + b2 P2
  h.position = glm::vec3(p);
  h.geometric_normal = glm::vec3(glm::normalize(glm::cross(p1 - p0, p2 - p0)));
  if (!scene.normals.empty()) {
    glm::vec3 n = float(b0) * scene.normals[t.v[0]] + float(bary.x) * scene.normals[t.v[1]] +
                  float(bary.y) * scene.normals[t.v[2]];
    float len = glm::length(n);
    h.normal = len > 0 ? n / len : h.geometric_normal;
  } else {
    h.normal = h.geometric_normal;
  }
  if (!scene.uvs.empty()) {
    h.uv = float(b0) * scene.uvs[t.v[0]] + float(bary.x) * scene.uvs[t.v[1]] + float(bary.y) * scene.uvs[t.v[2]];
  }
  face_viewer(h, eye);
  return h;
}

SurfaceHit sphere_surface(const Scene& scene, size_t s, const glm::dvec3& point, const glm::dvec3& eye) {
  const Sphere& sp = scene.spheres[s];
  SurfaceHit h;
  h.prim = scene.sphere_prim(s);
  h.material = sp.material;
  h.position = glm::vec3(point);
  glm::dvec3 n = glm::normalize(point - glm::dvec3(sp.center));
  h.normal = h.geometric_normal = glm::vec3(n);
  // u around the y axis, v from the south pole (0) to the north pole (1).
  double u = 0.5 + std::atan2(n.z, n.x) / (2 * std::numbers::pi);
  double v = 0.5 + std::asin(glm::clamp(n.y, -1.0, 1.0)) / std::numbers::pi;
  h.uv = glm::vec2(float(u), float(v));
  face_viewer(h, eye);
  return h;
}

}  // namespace rastray
