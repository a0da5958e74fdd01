#include "common/shading/shading.h"

#include <cmath>
#include <limits>

namespace rastray {

namespace {

// The unit vector from `from` to `to`. In float where its squared length is a normal float; in double below
// that, where float's v . v underflows to 0 and normalize gives 0 * inf = NaN (a scene 1e-19 across or
// smaller, docs/stiff_cases.md case 25): the same bits as before wherever float could do it.
glm::vec3 direction(const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 v = to - from;
  if (glm::dot(v, v) >= std::numeric_limits<float>::min()) return glm::normalize(v);
  const glm::dvec3 d = glm::dvec3(to) - glm::dvec3(from);
  return d == glm::dvec3(0) ? glm::vec3(0) : glm::vec3(glm::normalize(d));
}

}  // namespace

glm::vec3 albedo(const Scene& scene, const SurfaceHit& hit, TextureFilter filter) {
  const Material& m = scene.materials[hit.material];
  if (m.texture < 0) return m.diffuse;  // no texture: skip sampling
  return m.diffuse * scene.textures[m.texture].sample(hit.uv, filter);
}

glm::vec3 shade(const Scene& scene, const SurfaceHit& hit, const glm::dvec3& eye, std::span<const float> light_visible,
                TextureFilter filter) {
  const Material& m = scene.materials[hit.material];
  glm::vec3 kd = albedo(scene, hit, filter);
  glm::vec3 color = scene.ambient * kd;
  glm::vec3 v = direction(hit.position, glm::vec3(eye));
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (light_visible[i] <= 0.0f) continue;
    const PointLight& light = scene.lights[i];
    glm::vec3 l = direction(hit.position, light.position);
    float n_dot_l = glm::dot(hit.normal, l);
    if (n_dot_l <= 0.0f) continue;  // light behind the surface
    glm::vec3 c = kd * n_dot_l;  // Lambert: kd (n . l)
    if (m.shininess > 0 && (m.specular.x > 0 || m.specular.y > 0 || m.specular.z > 0)) {
      glm::vec3 h = glm::normalize(l + v);  // Blinn's half vector
      c += m.specular * std::pow(std::max(0.0f, glm::dot(hit.normal, h)), m.shininess);
    }
    color += light_visible[i] * light.color * c;
  }
  return color;
}

}  // namespace rastray
