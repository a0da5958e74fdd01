#include "common/scene/scene_builder.h"

#include <cmath>

#include "common/geometry/triangle3d.h"

namespace rastray {

std::vector<glm::vec3> area_weighted_normals(const std::vector<glm::dvec3>& positions,
                                             const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0));
  for (const glm::uvec3& t : triangles) {
    // |cross| = twice the area, so the sum weights each face by its area.
    glm::dvec3 n = glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
    for (int k = 0; k < 3; ++k) sum[t[k]] += n;
  }
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0, 0, 1));
  for (size_t i = 0; i < sum.size(); ++i) {
    double len = glm::length(sum[i]);
    if (len > 0) normals[i] = glm::vec3(sum[i] / len);
  }
  return normals;
}

int append_mesh(Scene& scene, const MeshData& mesh, const glm::dmat4& to_world, int material) {
  const uint32_t base = uint32_t(scene.positions.size());
  // Normals transform by the inverse transpose of the linear part.
  glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(to_world)));
  bool had_normals = !scene.normals.empty() || scene.positions.empty();
  bool had_uvs = !scene.uvs.empty() || scene.positions.empty();
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    scene.positions.push_back(glm::vec3(glm::dvec3(to_world * glm::dvec4(mesh.positions[i], 1.0))));
  }
  if (!mesh.normals.empty()) {
    // Earlier meshes without normals get theirs computed in finish_scene; pad for now.
    if (!had_normals) scene.normals.resize(base, glm::vec3(0));
    for (const glm::vec3& n : mesh.normals) {
      glm::dvec3 w = normal_matrix * glm::dvec3(n);
      double len = glm::length(w);
      scene.normals.push_back(len > 0 ? glm::vec3(w / len) : glm::vec3(0));
    }
  } else if (!scene.normals.empty()) {
    scene.normals.resize(scene.positions.size(), glm::vec3(0));  // filled in finish_scene
  }
  if (!mesh.uvs.empty()) {
    if (!had_uvs) scene.uvs.resize(base, glm::vec2(0));
    scene.uvs.insert(scene.uvs.end(), mesh.uvs.begin(), mesh.uvs.end());
  } else if (!scene.uvs.empty()) {
    scene.uvs.resize(scene.positions.size(), glm::vec2(0));
  }
  int dropped = 0;
  const uint32_t first_input = uint32_t(scene.input_index.size() + scene.degenerate_inputs.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    glm::uvec3 tri = mesh.triangles[t];
    glm::vec3 a = scene.positions[base + tri.x], b = scene.positions[base + tri.y], c = scene.positions[base + tri.z];
    // Zero area after the transform (repeated or collinear vertices): no pixel can see it. Decided exactly
    // (orient2d in the three projections): the cross product in double rounds a sliver whose vertices differ
    // by many orders of magnitude to zero, and a collinear triple to a small non-zero vector.
    if (geometry::triangle_degenerate_3d(glm::dvec3(a), glm::dvec3(b), glm::dvec3(c))) {
      ++dropped;
      scene.degenerate_inputs.push_back(first_input + uint32_t(t));
      continue;
    }
    int m = mesh.materials.empty() ? material : mesh.materials[t];
    scene.triangles.push_back(Triangle{{base + tri.x, base + tri.y, base + tri.z}, m});
    scene.input_index.push_back(first_input + uint32_t(t));
  }
  scene.degenerate_triangles += dropped;
  return dropped;
}

void finish_scene(Scene& scene) {
  if (scene.normals.empty()) return;
  // Vertices with a zero normal came from meshes without normals: compute area-weighted ones.
  std::vector<glm::dvec3> pos(scene.positions.begin(), scene.positions.end());
  std::vector<glm::uvec3> tris;
  for (const Triangle& t : scene.triangles) tris.emplace_back(t.v[0], t.v[1], t.v[2]);
  std::vector<glm::vec3> computed;
  for (size_t i = 0; i < scene.normals.size(); ++i) {
    if (scene.normals[i] != glm::vec3(0)) continue;
    if (computed.empty()) computed = area_weighted_normals(pos, tris);
    scene.normals[i] = computed[i];
  }
}

}  // namespace rastray
