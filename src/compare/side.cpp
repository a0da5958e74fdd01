#include "compare/side.h"

#include "common/shading/rounding_bound.h"

namespace rastray {

double SideDescription::point_roundoff() const {
  const bool float_points =
      kind == SideKind::Gl || (kind == SideKind::RayCaster && options.precision == Precision::Float);
  return float_points ? kFloatRoundoff : kDoubleRoundoff;
}

nlohmann::json to_json(const SideDescription& side) {
  static constexpr const char* kKinds[] = {"rasterizer", "raycaster", "gl"};
  nlohmann::json j = {{"kind", kKinds[size_t(side.kind)]},
                      {"tessellates", side.tessellates()},
                      {"float_arithmetic", side.float_arithmetic()},
                      {"depth_format", side.depth_format()}};
  if (side.kind == SideKind::RayCaster)
    j["root_finder"] = std::string(name_of(side.options.roots.method, kRootFinderNames));
  return j;
}

}  // namespace rastray
