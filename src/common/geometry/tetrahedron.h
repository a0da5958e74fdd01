// Tetrahedra by half-spaces: a point is inside when, for each face, it lies on the same closed side
// as the opposite vertex, each side an exact orient3d sign of consistent orientation (so the test
// holds for either vertex order). Two tetrahedra meet iff a vertex of one is inside the other or an
// edge of one meets a face of the other (the intersection, when not empty, has an extreme point of
// one of those kinds). Exact; flat tetrahedra are handled as their faces. docs/stiff_cases.md, case 9.
#pragma once
#include <array>
#include <glm/glm.hpp>

namespace rastray::geometry {

using Tetrahedron = std::array<glm::dvec3, 4>;

// Is p inside the closed tetrahedron (faces count)? Exact, either orientation.
bool point_in_tetrahedron(const glm::dvec3& p, const Tetrahedron& t);
// Do the closed tetrahedra share a point? Exact.
bool tetrahedra_intersect(const Tetrahedron& a, const Tetrahedron& b);

}  // namespace rastray::geometry
