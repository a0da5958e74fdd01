// PLY, STL (ASCII and binary), OFF and glTF 2.0 (.gltf with its .bin and images, .glb) through Assimp:
// triangles, normals and UVs where the file has them, glTF materials (assimp_materials.h), every node's
// transform applied. Bad input is one InputError naming the file: the declared sizes are checked before
// Assimp reads anything (mesh_size_check.h), Assimp's own error becomes the message's reason, and
// non-finite numbers are refused as the OBJ path refuses them.
#pragma once
#include <filesystem>
#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace rastray {

// Appends the mesh file at `path` to `scene`, transformed by to_world; material_override >= 0 replaces its
// materials. Throws InputError on bad input.
void append_assimp_mesh(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world,
                        int material_override);

// Largest file read (the mesh, a glTF's buffers; checked before reading), as for OBJ.
inline constexpr uint64_t kMaxMeshFileBytes = 1ull << 30;
// Most triangles one file may make once its node tree's instances are counted (2^24, about 600 MiB of scene).
inline constexpr uint64_t kMaxMeshFileTriangles = 1ull << 24;
// Deepest node tree walked; deeper ones (or a node that is its own ancestor) are refused.
inline constexpr int kMaxNodeDepth = 256;

}  // namespace rastray
