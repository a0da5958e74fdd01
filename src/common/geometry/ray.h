// A ray o + t d in double precision; methods that compute in float convert on entry.
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

struct Ray {
  glm::dvec3 origin{0};
  glm::dvec3 dir{0, 0, -1};  // not necessarily unit length
  // The tie rule's symbolic nudge of the direction, dir + e * tie_first + e^2 * tie_second: a ray exactly
  // through a shared edge or vertex goes to the triangle the nudged ray hits. A camera ray uses the
  // camera's right and down, the same nudge as the rasterizer's top-left rule (+e, +e^2 on the screen).
  glm::dvec3 tie_first{0.8017, 0.5117, 0.3089};
  glm::dvec3 tie_second{-0.2941, 0.7307, -0.6161};
  // A shadow ray from a surface point (common/shading/near_hit_bound.h): when near_bounded, a shadow query
  // does not count a hit within the primitive's rounding of the origin, nor within reach of origin_error, how
  // far the origin may be from the point it stands for, per axis. Off for camera rays and for the epsilon knob.
  bool near_bounded = false;
  glm::dvec3 origin_error{0};
};

}  // namespace rastray::geometry
