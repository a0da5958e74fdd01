// The scene as GL vertex data: one vertex per triangle corner (no sharing, so each triangle can carry its
// face normal), in the order of raster_triangles(): the scene's triangles, then each sphere's tessellation.
#pragma once
#include <cstdint>
#include <vector>

#include "common/scene/scene.h"
#include "common/shading/drawn_triangles.h"

namespace rastray::glref {

struct GlVertex {
  float position[3];  // world space
  float normal[3];  // the scene's vertex normal, or the face normal when it has none
  float uv[2];
  float face_normal[3];  // unit cross(p1 - p0, p2 - p0), as triangle_surface computes it
  uint32_t prim;  // the primitive id (a sphere's triangles all carry the sphere's)
};

// One draw call: consecutive triangles of one material, or one sphere.
struct DrawRun {
  int first_triangle = 0;
  int triangle_count = 0;
  int material = 0;
  int sphere = -1;  // >= 0: the sphere these triangles tessellate
};

struct SceneMesh {
  std::vector<GlVertex> vertices;  // 3 per triangle
  std::vector<DrawRun> runs;  // in scene order, so equal depths go to the lower prim id (GL_LESS)
};

SceneMesh build_scene_mesh(const Scene& scene, const std::vector<RasterTriangle>& triangles);

}  // namespace rastray::glref
