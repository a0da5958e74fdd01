#include "raytrace/accel_memory.h"

#include <string>

#include "common/shading/drawn_triangles.h"

namespace rastray::raytrace {

void check_accel_memory(const Scene& scene, const RenderOptions& options) {
  if (!options.memory.limited() || options.accel == AccelStructure::None) return;
  const uint64_t prims = scene.primitive_count();
  options.memory.check(bytes_times(prims, kAccelBytesPerPrimitive),
                       "the raycaster's --accel " + std::string(name_of(options.accel, kAccelNames)) +
                           " over the scene's " + std::to_string(prims) + " primitives",
                       "", scene_and_frame_bytes(scene));
}

}  // namespace rastray::raytrace
