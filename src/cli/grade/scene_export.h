// What `rastray export` writes (docs/grading.md, "The export"): the scene flattened to what a student's own loops
// need. Every triangle with its world positions, normals, uvs and material, the camera with its basis and pixel
// convention, the materials, the lights; as JSON (scene.json) and as a plain text format a first-year program
// can parse with a word-by-word reader (scene.txt), each texture beside them as a colour PFM. Numbers are
// written so that they read back to the same float (9 significant digits) or double (17): a student's loop
// starts from exactly the numbers rastray's loops use.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/scene/scene.h"

namespace rastray::cli::grade {

// Throws InputError for a scene with a torus, cylinder or capsule (the export has triangles and spheres only).
void check_exportable(const Scene& scene, const std::string& name);
// Writes scene.json, scene.txt and texture_K.pfm into `out` (made when missing), all or nothing; `inputs`: the
// run's input files, which are never overwritten.
void write_export(const Scene& scene, const std::filesystem::path& out, const std::vector<std::string>& inputs);

}  // namespace rastray::cli::grade
