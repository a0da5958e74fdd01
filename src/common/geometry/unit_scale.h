// The scale that brings a shape to unit size: the power of two 2^-e with x 2^-e in [1, 2). Multiplying by a
// power of two is exact (unless it overflows or underflows), so a ray and a shape scaled by it lose no bit,
// and a ray's parameter t is unchanged when its origin and direction are scaled alike. The root finders work
// at this scale, so their coefficients are O(1) whatever the scene's unit: one view at scale 1e-6, 1 or 1e6
// gives them the same numbers up to the rounding of the scene's own coordinates.
#pragma once
#include <algorithm>
#include <cmath>

namespace rastray::geometry {

// 2^-ilogb(x) for a positive finite x, the exponent kept within double's normal range; 1 otherwise.
inline double unit_scale(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  return std::ldexp(1.0, std::clamp(-std::ilogb(x), -1022, 1023));
}

}  // namespace rastray::geometry
