// Loading a Scene: a JSON scene file, or a bare mesh file (mesh_file.h) framed automatically (docs/conventions.md).
#pragma once
#include <filesystem>
#include <string>

#include "common/scene/scene.h"
#include "common/util/memory_budget.h"

namespace rastray {

// Loads a .json scene or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb); throws InputError naming the file, line or field.
// What would pass `budget` (a JSON document, an OBJ, a shape, the textures, the camera's frame) is refused before it
// is allocated, naming the file or field (common/util/memory_budget.h).
Scene load_scene(const std::filesystem::path& path, const MemoryBudget& budget = {});
// Parses scene JSON text; relative paths resolve against base_dir; `origin` names it in errors.
Scene parse_scene_json(const std::string& text, const std::filesystem::path& base_dir, const std::string& origin,
                       const MemoryBudget& budget = {});
// The scene built into the binary: a textured torus on a checker floor, a sphere, one shadowing light.
Scene default_scene();
// Frames a scene's geometry as a bare mesh is framed (camera and one white light at the eye; docs/conventions.md,
// "Bare OBJ framing").
void frame_bare_mesh(Scene& scene, int width, int height);
// Sets the image size, keeping everything else of the camera.
void resize_camera(Scene& scene, int width, int height);

}  // namespace rastray
