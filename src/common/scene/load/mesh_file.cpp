#include "common/scene/load/mesh_file.h"

#include "common/image/file_bytes.h"
#include "common/scene/load/assimp_loader.h"
#include "common/scene/load/obj_loader.h"
#include "common/util/errors.h"

namespace rastray {

namespace {
bool is_assimp_file(const std::filesystem::path& path) {
  std::string e = lower_extension(path);
  return e == ".ply" || e == ".stl" || e == ".off" || e == ".gltf" || e == ".glb";
}
}  // namespace

bool is_mesh_file(const std::filesystem::path& path) { return lower_extension(path) == ".obj" || is_assimp_file(path); }

void append_mesh_file(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world,
                      int material_override, const MemoryBudget& budget) {
  if (lower_extension(path) == ".obj") return append_obj(scene, path, to_world, material_override, budget);
  // Assimp's formats are not estimated here: the process that reads them is to get what is left of the budget
  // as its address-space limit, budget.left(scene_bytes(scene)) (scene_memory.h).
  if (is_assimp_file(path)) return append_assimp_mesh(scene, path, to_world, material_override);
  throw InputError(path.string() + ": expected " + kMeshFileKinds);
}

}  // namespace rastray
