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
// The teapot in a stadium: a UV sphere of `triangles` triangles (radius 1, seen from close by) inside a
// stadium 200 times its size (a floor and a ring of 64 wall quads): the uniform grid's classic failure.
Scene stadium_scene(size_t triangles, int width, int height);
// Very unequal triangles: `triangles` small ones (edge ~1e-2) and one in a hundred of that count large
// (edge ~0.5), all spread over the unit cube: the object-median BVH's classic failure (every node holds a
// few large triangles, so every box spans most of the cube).
Scene unequal_scene(size_t triangles, int width, int height);
// "sphere:N" / "soup:N" / "stadium:N" / "unequal:N" (N may be written 1e6) -> the scene; std::nullopt when `arg` is not of that form.
// Throws InputError for a malformed or out-of-range N.
std::optional<Scene> generated_scene(const std::string& arg, int width, int height);

}  // namespace rastray::bench
