// Appending meshes to a Scene while it is being loaded (the only code that mutates one).
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "common/scene/scene.h"

namespace rastray {

// A mesh in its own space before it joins the scene; normals/uvs empty or one per position.
struct MeshData {
  std::vector<glm::dvec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::uvec3> triangles;
  std::vector<int> materials;  // per triangle; empty: all use the mesh material
};

// Area-weighted vertex normals: each triangle adds its unnormalized cross product to its vertices.
std::vector<glm::vec3> area_weighted_normals(const std::vector<glm::dvec3>& positions,
                                             const std::vector<glm::uvec3>& triangles);

// Adds `mesh`, transformed by `to_world`, to the scene with material `material` (where the mesh has
// no per-triangle materials). Zero-area triangles are dropped and counted; returns how many were.
int append_mesh(Scene& scene, const MeshData& mesh, const glm::dmat4& to_world, int material);

// Makes the vertex arrays consistent after all meshes were added: when any mesh had normals (or uvs),
// the others get computed normals (or zero uvs).
void finish_scene(Scene& scene);

}  // namespace rastray
