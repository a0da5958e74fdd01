// The triangles tinyobjloader 2.0.0rc10 (Debian's) makes of one face, reproduced step for step in its
// float arithmetic: a quad split along its shorter diagonal, a larger face clipped by its ear test in the
// plane of two coordinate axes. The OBJ loader keeps this for convex faces, so every mesh that loaded
// before loads into the very same triangles; tests/common/tinyobj_triangulation_test.cpp holds it to
// tinyobjloader's own output.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace rastray {

// `corners` are the face's positions in order (as tinyobjloader read them, in float); the result is
// index triples into them. A face its ear test gets stuck on keeps only the triangles cut so far.
std::vector<std::array<int, 3>> tinyobj_triangles(std::span<const glm::vec3> corners);

}  // namespace rastray
