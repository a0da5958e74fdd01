#include "compare/depth_bound.h"

#include <algorithm>
#include <cmath>

#include "common/shading/rounding_bound.h"

namespace rastray {

namespace {
// The hit point's rounding at unit roundoff u, seen along the ray (a ray grazing the surface: unbounded).
double along_ray(const ExactDepth& e, double u) {
  const double point = gamma(32, u) * (e.magnitude + e.extent);
  return e.cosine > 0 ? point / e.cosine : INFINITY;
}
}  // namespace

double depth_rounding_bound(const SideDescription& side, const ExactDepth& e, bool curved, const CameraFrame& cam) {
  double bound = kFloatRoundoff * std::abs(e.depth) + along_ray(e, side.point_roundoff());
  if (curved && side.kind == SideKind::RayCaster) {
    const geometry::RootFinding& f = side.options.roots;
    const double chord = e.extent + (f.bound == geometry::RootBound::None ? e.distance : 0.0);
    bound += e.cosine > 0 ? f.tolerance * chord / e.cosine : INFINITY;
  }
  if (side.kind == SideKind::Gl) {
    const double n = cam.near_plane, f = cam.far_plane;
    bound += e.depth * e.depth * (f - n) / (n * f) * 0x1p-25;
  }
  return bound;
}

double reference_depth_error(const ExactDepth& e) { return along_ray(e, kDoubleRoundoff); }

}  // namespace rastray
