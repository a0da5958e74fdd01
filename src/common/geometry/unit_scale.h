// The scale that brings a shape to unit size: the power of two 2^-e with x 2^-e in [1, 2). Multiplying by a
// power of two is exact (unless it overflows or underflows), so a ray and a shape scaled by it lose no bit,
// and a ray's parameter t is unchanged when its origin and direction are scaled alike. The root finders work
// at this scale, so their coefficients are O(1) whatever the scene's unit: one view at scale 1e-6, 1 or 1e6
// gives them the same numbers up to the rounding of the scene's own coordinates.
#pragma once
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace rastray::geometry {

// -ilogb(x) for a positive finite x, kept within double's normal exponents; 0 otherwise.
inline int unit_exponent(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 0;
  return std::clamp(-std::ilogb(x), -1022, 1023);
}
// 2^unit_exponent(x): x times it lies in [1, 2).
inline double unit_scale(double x) { return std::ldexp(1.0, unit_exponent(x)); }

// |v| without the overflow or underflow of its square: v is scaled to unit size first, exactly.
inline double unit_safe_length(const glm::dvec3& v) {
  const int e = unit_exponent(std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}));
  return std::ldexp(glm::length(glm::dvec3(std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e))), -e);
}

}  // namespace rastray::geometry
