// Procedural meshes used by the scenes: quads, boxes, tori, UV spheres, grids.
#pragma once
#include "common/scene/scene_builder.h"

namespace rastray::shapes {

// A quad from corner c spanning edges u and v (two triangles), uv (0,0)..(uv_scale,uv_scale).
MeshData quad(glm::dvec3 c, glm::dvec3 u, glm::dvec3 v, double uv_scale = 1.0);
// An axis-aligned box centred at the origin with the given full size; flat faces, each face uv 0..1.
MeshData box(glm::dvec3 size);
// A torus around the y axis: major radius R, minor radius r; smooth normals, uvs around both circles.
MeshData torus(double major_radius, double minor_radius, int major_segments, int minor_segments);
// A UV sphere (latitude/longitude), smooth normals: the rasterizer's stand-in for an analytic sphere.
MeshData uv_sphere(glm::dvec3 center, double radius, int segments);
// How many triangles uv_sphere(..., segments) makes, without making them (for the memory budget).
size_t uv_sphere_triangles(int segments);
// A regular grid of n x n cells on the xz plane, size s: every interior edge and vertex shared.
MeshData grid(int n, double size);

}  // namespace rastray::shapes
