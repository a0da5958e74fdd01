// A ray o + t d in double precision; methods that compute in float convert on entry.
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

struct Ray {
  glm::dvec3 origin{0};
  glm::dvec3 dir{0, 0, -1};  // not necessarily unit length
};

}  // namespace rastray::geometry
