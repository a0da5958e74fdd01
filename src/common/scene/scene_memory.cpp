#include "common/scene/scene_memory.h"

namespace rastray {

namespace {
template <class T>
uint64_t held(const std::vector<T>& v) {
  return uint64_t(v.capacity()) * sizeof(T);
}
}  // namespace

uint64_t scene_bytes(const Scene& scene) {
  uint64_t bytes = held(scene.positions) + held(scene.normals) + held(scene.uvs) + held(scene.triangles) +
                   held(scene.spheres) + held(scene.analytic) + held(scene.meshes) + held(scene.materials) +
                   held(scene.lights) + held(scene.degenerate_inputs) + held(scene.input_index);
  for (const Texture& t : scene.textures) bytes += held(t.texels);
  return bytes;
}

}  // namespace rastray
