// OBJ + MTL through tinyobjloader: polygons triangulated (face_triangulation.h), missing normals computed,
// missing UVs allowed.
// The text is checked line by line first (obj_validate.h), so bad input names its file and line.
#pragma once
#include <filesystem>

#include "common/scene/load/texture_file.h"  // load_texture_file
#include "common/scene/scene.h"
#include "common/util/memory_budget.h"

namespace rastray {

// Appends the OBJ at `path` to `scene`, transformed by to_world. Its .mtl materials and map_Kd textures
// join the scene's; material_override >= 0 replaces them all. Throws InputError on bad input.
// A missing or unreadable .mtl or texture is a warning (the default grey, or the diffuse colour).
// An OBJ whose loading would pass `budget` (obj_memory.h's estimates, with the scene it joins) is refused
// before tinyobjloader parses it, or before its mesh is built.
void append_obj(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world, int material_override,
                const MemoryBudget& budget = {});

// Largest OBJ or MTL file read (checked before reading).
inline constexpr uint64_t kMaxObjFileBytes = 1ull << 30;

}  // namespace rastray
