#include "common/scene/load/mesh_file.h"

#include <algorithm>

#include "common/image/file_bytes.h"
#include "common/scene/load/assimp_loader.h"
#include "common/scene/load/obj_loader.h"
#include "common/scene/scene_memory.h"
#include "common/util/errors.h"
#include "common/util/sandboxed_child.h"

namespace rastray {

namespace {
bool is_assimp_file(const std::filesystem::path& path) {
  std::string e = lower_extension(path);
  return e == ".ply" || e == ".stl" || e == ".off" || e == ".gltf" || e == ".glb";
}

// The child that reads a mesh gets what is left of the budget (beside what the scene holds already) as its
// address space, plus the 256 MiB its own code and libraries map, and never more than the default 2 GiB.
ChildLimits child_limits(const Scene& scene, const MemoryBudget& budget) {
  ChildLimits limits;
  if (!budget.limited()) return limits;
  const uint64_t left = budget.left(scene_bytes(scene));
  limits.memory_bytes = std::min<uint64_t>(limits.memory_bytes, left + (256ull << 20));
  return limits;
}
}  // namespace

bool is_mesh_file(const std::filesystem::path& path) { return lower_extension(path) == ".obj" || is_assimp_file(path); }

void append_mesh_file(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world,
                      int material_override, const MemoryBudget& budget) {
  if (lower_extension(path) == ".obj") return append_obj(scene, path, to_world, material_override, budget);
  if (is_assimp_file(path))
    return append_assimp_mesh(scene, path, to_world, material_override, child_limits(scene, budget));
  throw InputError(path.string() + ": expected " + kMeshFileKinds);
}

}  // namespace rastray
