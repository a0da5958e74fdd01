// Generated meshes for `rastray bench`: scene arguments "sphere:N" (a UV sphere of about N triangles) and
// "soup:N" (N random triangles in a cube), framed as a bare mesh (docs/conventions.md) at the requested size.
#pragma once
#include <optional>
#include <string>

#include "common/scene/scene.h"

namespace rastray::bench {

// A UV sphere of radius 1 with about `triangles` triangles (at least 8), smooth normals.
Scene sphere_scene(size_t triangles, int width, int height);
// `triangles` random triangles in the unit cube, each about the size a mesh of that count would have
// (edges ~ 2 N^(-1/2)), from a fixed seed: the same soup every run.
Scene soup_scene(size_t triangles, int width, int height);
// "sphere:N" / "soup:N" (N may be written 1e6) -> the scene; std::nullopt when `arg` is not of that form.
// Throws InputError for a malformed or out-of-range N.
std::optional<Scene> generated_scene(const std::string& arg, int width, int height);

}  // namespace rastray::bench
