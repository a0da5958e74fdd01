// PLY, STL (ASCII and binary), OFF and glTF 2.0 (.gltf with its .bin and images, .glb), read by Assimp in a
// child process: triangles, normals and UVs where the file has them, glTF materials, every node's transform
// applied. Bad input is one InputError naming the file: the declared sizes and the structure are checked
// here before Assimp reads anything (mesh_size_check.h), then rastray-import (src/import/) runs Assimp under
// a memory and a CPU-time limit and hands back the flattened mesh (mesh_reply.h), which is checked again
// here. Assimp's own error becomes the message's reason; a crash, an abort, a hang or a limit reached in the
// child is "m.ply: the PLY importer (Assimp) failed on it: killed by signal 11 (SIGSEGV)".
#pragma once
#include <filesystem>
#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "common/util/sandboxed_child.h"

namespace rastray {

// Appends the mesh file at `path` to `scene`, transformed by to_world; material_override >= 0 replaces its
// materials. Throws InputError on bad input.
void append_assimp_mesh(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world,
                        int material_override, const ChildLimits& limits = {});

// Largest file read (the mesh, a glTF's buffers; checked before reading), as for OBJ.
inline constexpr uint64_t kMaxMeshFileBytes = 1ull << 30;
// Most triangles one file may make once its node tree's instances are counted (2^24, about 600 MiB of scene).
inline constexpr uint64_t kMaxMeshFileTriangles = 1ull << 24;
// Deepest node tree walked; deeper ones (or a node that is its own ancestor) are refused.
inline constexpr int kMaxNodeDepth = 256;

}  // namespace rastray
