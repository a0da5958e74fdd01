// An orthonormal frame around a unit axis: e1 perpendicular to it, built from the coordinate axis least
// parallel to it (x, unless |axis.x| >= 0.9, then y), and e2 = axis x e1, so (e1, e2, axis) is right-handed.
// One rule for every frame the project builds (the torus's, the tessellations', the lab's circles), so the
// same axis always gives the same e1.
#pragma once
#include <cmath>
#include <glm/glm.hpp>

namespace rastray::geometry {

template <class V>
struct AxisFrame {
  V e1, e2;
};

template <class V>
AxisFrame<V> axis_frame(const V& axis) {
  V helper = std::abs(axis.x) < 0.9 ? V(1, 0, 0) : V(0, 1, 0);
  V e1 = glm::normalize(glm::cross(axis, helper));
  return {e1, glm::cross(axis, e1)};
}

}  // namespace rastray::geometry
