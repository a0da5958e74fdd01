#include "common/shading/shading.h"

#include <algorithm>
#include <cmath>

namespace rastray {

namespace {

// The unit vector from `from` to `to`, in double. Scaled to its largest component first, so that d . d neither
// underflows (a scene 1e-160 across or smaller, docs/stiff_cases.md case 25) nor overflows: normalize would give
// 0 * inf = NaN.
glm::vec3 direction(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 d = to - from;
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (largest == 0.0) return glm::vec3(0);
  return glm::vec3(glm::normalize(d / largest));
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
  // The directions to the eye and the light from the point in double: the float position is off by up to half
  // its spacing (0.5 at 10^7), which would turn the directions of a scene far from the origin.
  glm::vec3 v = direction(hit.point, eye);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (light_visible[i] <= 0.0f) continue;
    const PointLight& light = scene.lights[i];
    glm::vec3 l = direction(hit.point, glm::dvec3(light.position));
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
