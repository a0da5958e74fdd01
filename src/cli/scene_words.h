// The scene in words for the console: what it has (triangles, spheres, analytic shapes, lights, ...) and
// which of the loops' stages it leaves out because it has nothing for them, each with the reason. A torus
// made of triangles (the built-in scene's) is triangles: the line says so instead of reading "no tori".
#pragma once
#include <string>

#include "common/scene/scene.h"

namespace rastray::cli {

// "4 098 triangles in 3 objects, 1 sphere, no analytic shapes, 1 light casting shadows, vertex normals".
std::string scene_has_words(const Scene& scene);
// "texture sampling (no textures); ...; analytic surfaces (no tori, cylinders or capsules solved as
// equations: the scene's curved shapes, if any, are triangle meshes)", or "nothing".
std::string left_out_words(const Scene& scene);

}  // namespace rastray::cli
