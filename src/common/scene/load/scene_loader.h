// Loading a Scene: a JSON scene file, or a bare mesh file (mesh_file.h) framed automatically (docs/conventions.md).
#pragma once
#include <filesystem>
#include <string>

#include "common/scene/scene.h"

namespace rastray {

// Loads a .json scene or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb); throws InputError naming the file, line or field.
Scene load_scene(const std::filesystem::path& path);
// Parses scene JSON text; relative paths resolve against base_dir; `origin` names it in errors.
Scene parse_scene_json(const std::string& text, const std::filesystem::path& base_dir, const std::string& origin);
// The scene built into the binary: a textured torus on a checker floor, a sphere, one shadowing light.
Scene default_scene();
// Frames a scene's geometry as a bare mesh is framed (camera and one white light at the eye; docs/conventions.md,
// "Bare OBJ framing").
void frame_bare_mesh(Scene& scene, int width, int height);
// Sets the image size, keeping everything else of the camera.
void resize_camera(Scene& scene, int width, int height);

}  // namespace rastray
