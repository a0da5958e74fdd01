// How the OBJ loader cuts a face of more than three corners into triangles. A convex face keeps the
// triangles tinyobjloader gives it (so meshes load as they always did); any other face is projected onto
// the plane its Newell normal is most aligned with and ear cut (geometry/ear_cut.h), so a concave face
// becomes triangles that tile it without overlapping. A face ear cutting cannot tile (it crosses itself,
// or has no area) keeps tinyobjloader's triangles, and the loader warns about it.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace rastray {

enum class FaceCut {
  Convex,  // tinyobjloader's triangles (tinyobj_triangulation.h)
  EarCut,  // concave (or touching itself): ear cut, the triangles tile the face
  NotSimple,  // crossing itself or flat: tinyobjloader's triangles, which may overlap
};

struct FaceTriangles {
  std::vector<std::array<int, 3>> triangles;  // index triples into the face's corners, wound like the face
  FaceCut cut = FaceCut::Convex;
};

// `corners`: the face's positions in order (float, as read).
FaceTriangles triangulate_face(std::span<const glm::vec3> corners);

// The face projected onto the coordinate plane its Newell normal (its vector area) is most aligned with,
// the two remaining axes in cyclic order (exact: float to double).
std::vector<glm::dvec2> project_to_dominant_plane(std::span<const glm::vec3> corners);

// Do the triangles tile the polygon: every one wound like it (or flat) and no two overlapping? Exact.
// With ear cutting's triangles, whose signed areas always add up to the polygon's, this says they
// cover its inside once and its outside never.
bool triangles_tile_polygon(std::span<const glm::dvec2> poly, std::span<const std::array<int, 3>> triangles);

}  // namespace rastray
