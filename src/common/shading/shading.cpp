#include "common/shading/shading.h"

#include <cmath>

namespace rastray {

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
  glm::vec3 v(glm::normalize(eye - hit.point));
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (light_visible[i] <= 0.0f) continue;
    const PointLight& light = scene.lights[i];
    glm::vec3 l(glm::normalize(glm::dvec3(light.position) - hit.point));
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
