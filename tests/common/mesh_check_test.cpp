// rastray check's engine: a closed mesh is clean; known self-intersections and non-manifold edges are found.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "common/scene/load/scene_loader.h"
#include "common/scene/mesh_check.h"
#include "common/scene/scene_builder.h"
#include "common/scene/shapes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

Scene with_meshes(const std::vector<std::pair<MeshData, glm::dmat4>>& meshes) {
  Scene s;
  s.materials.push_back(Material{});
  for (const auto& [m, to_world] : meshes) append_mesh(s, m, to_world, 0);
  return s;
}

TEST(MeshCheck, ClosedMeshesAreClean) {
  for (const MeshData& m :
       {shapes::box({1, 2, 3}), shapes::torus(1, 0.3, 24, 12), shapes::uv_sphere({0, 0, 0}, 1, 16)}) {
    MeshCheck c = check_mesh(with_meshes({{m, glm::dmat4(1)}}));
    EXPECT_TRUE(c.degenerate.empty());
    EXPECT_TRUE(c.non_manifold_edges.empty());
    EXPECT_TRUE(c.self_intersections.empty());
    EXPECT_EQ(c.boundary_edges, 0u);  // closed: every edge has two faces (seam vertices are welded)
    EXPECT_GT(c.candidate_pairs, 0u);  // neighbours' boxes overlap and went to the exact test
  }
  MeshCheck cube = check_mesh(load_scene(test::asset("meshes/cube.obj")));
  EXPECT_TRUE(cube.self_intersections.empty());
}

TEST(MeshCheck, InterpenetratingBoxesAreFoundAndOnlyAcrossTheBoxes) {
  glm::dmat4 moved = glm::rotate(glm::translate(glm::dmat4(1), {0.5, 0.3, 0.2}), 0.4, glm::dvec3(0, 1, 0));
  Scene s = with_meshes({{shapes::box({1, 1, 1}), glm::dmat4(1)}, {shapes::box({1, 1, 1}), moved}});
  MeshCheck c = check_mesh(s);
  ASSERT_FALSE(c.self_intersections.empty());
  for (const auto& pair : c.self_intersections) {
    EXPECT_LT(pair[0], 12u);  // one from the first box ...
    EXPECT_GE(pair[1], 12u);  // ... and one from the second
  }
}

TEST(MeshCheck, TouchingAtASharedEdgeIsNotAnIntersectionButAThirdFaceIsNonManifold) {
  MeshData fin;
  fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};  // three faces on the edge 0-1
  MeshCheck c = check_mesh(with_meshes({{fin, glm::dmat4(1)}}));
  EXPECT_TRUE(c.self_intersections.empty());
  ASSERT_EQ(c.non_manifold_edges.size(), 1u);
}

TEST(MeshCheck, DegenerateInputTrianglesAreListedByInputNumber) {
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 3}, {0, 1, 2}, {1, 1, 3}};
  MeshCheck c = check_mesh(with_meshes({{m, glm::dmat4(1)}}));
  EXPECT_EQ(c.degenerate, (std::vector<uint32_t>{1, 2}));
}

}  // namespace
}  // namespace rastray
