// A mesh file by its extension: .obj through the project's own checked loader (obj_loader.h), .ply,
// .stl, .off, .gltf and .glb through Assimp in a child process (assimp_loader.h).
#pragma once
#include <filesystem>
#include <glm/glm.hpp>
#include <string>

#include "common/scene/scene.h"
#include "common/util/memory_budget.h"

namespace rastray {

// ".obj", ".ply", ... (lower case), for messages: "an .obj, .ply, .stl, .off, .gltf or .glb mesh".
inline constexpr const char* kMeshFileKinds = "an .obj, .ply, .stl, .off, .gltf or .glb mesh";

// Whether `path`'s extension (any case) is one of the mesh formats.
bool is_mesh_file(const std::filesystem::path& path);

// Appends the mesh at `path` (its format by extension) to `scene`; throws InputError on bad input, and when
// loading it would pass `budget` with what the scene and the budget hold already. The
// formats other than OBJ are read by a child process whose address space is what is left of the budget
// (assimp_loader.h).
void append_mesh_file(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world,
                      int material_override, const MemoryBudget& budget = {});

}  // namespace rastray
