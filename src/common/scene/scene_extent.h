// How far from the origin a scene may reach. The shading works in float and normalizes vectors between
// two points as v / sqrt(v . v): beyond about 1.8e19 the square overflows, every light is lost and the
// depths, stored as float, become +inf although pixels are covered. Coordinates within +-1e18 keep every
// difference of two scene points (up to 3.5e18 across a diagonal) squarable in float, so the loaders
// refuse anything farther (docs/robustness.md).
#pragma once
#include <cmath>
#include <glm/glm.hpp>

namespace rastray {

inline constexpr double kMaxSceneCoordinate = 1e18;
// For messages: "expected ... within +-1e18 (...)".
inline constexpr const char* kSceneExtentText = "within +-1e18 (rastray's shading squares distances in float)";

inline bool within_scene_extent(double v) { return std::fabs(v) <= kMaxSceneCoordinate; }
inline bool within_scene_extent(const glm::dvec3& v) {
  return within_scene_extent(v.x) && within_scene_extent(v.y) && within_scene_extent(v.z);
}

}  // namespace rastray
