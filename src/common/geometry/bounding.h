// Bounding volumes of point sets, the cheap first test before an exact one: the axis-aligned box
// (exact: min and max), and a sphere by Ritter's pass ("An Efficient Bounding Sphere", Graphics Gems,
// 1990) or centred on the box, whichever is smaller. The sphere's radius is rounded up so every input
// point is inside it in exact arithmetic, not only in floating point.
#pragma once
#include <glm/glm.hpp>
#include <span>

#include "common/geometry/boxes.h"

namespace rastray::geometry {

struct BoundingSphere {
  glm::dvec3 center{0};
  double radius = -1;  // negative: empty
};

// The smallest axis-aligned box containing the points (lo > hi for no points).
Box3 bounding_box(std::span<const glm::dvec3> points);
// A sphere containing every point (exactly); not the smallest one: at most the box-centred sphere,
// at least half the set's diameter (tests: up to 1.31 times that lower bound).
BoundingSphere bounding_sphere(std::span<const glm::dvec3> points);
// Is p inside the closed sphere (in double)?
bool point_in_sphere(const glm::dvec3& p, const BoundingSphere& s);

}  // namespace rastray::geometry
