// The edge-function variants of the fast rasterizer beside triangle_setup.h's exact antisymmetric double:
// plain single-precision float, and fixed point (vertices snapped to a 1/16 or 1/256 pixel grid, integers).
#pragma once
#include <cmath>
#include <cstdint>

#include "common/shading/render_options.h"
#include "raster/triangle_setup.h"

namespace rastray::raster {

// Sub-pixel bits of a fixed-point variant (0: not fixed point).
constexpr int fixed_bits(EdgeFunctions e) {
  return e == EdgeFunctions::Fixed4 ? 4 : e == EdgeFunctions::Fixed8 ? 8 : 0;
}

// Screen coordinates whose sub-pixel count reaches 2^62 cannot be held by the integers below: such a
// triangle (a vertex ~10^16 pixels off screen) is not drawn by the fixed-point variants.
inline constexpr double kFixedLimit = 4611686018427387904.0;  // 2^62

// v rounded to the nearest multiple of 2^-bits (ties to even), the grid the fixed-point variants snap to.
inline double snap_to_grid(double v, int bits) {
  const double scale = std::ldexp(1.0, bits);
  return std::nearbyint(v * scale) / scale;
}

// Edge function of a -> b at p, all three on the 2^-bits grid, in integer sub-pixel units: exact, so the
// triangle on the other side of a shared edge gets exactly the negated value and nothing can crack. 64-bit
// products, and 128-bit ones where they would overflow (vertices millions of pixels off screen). Returned as
// double, which keeps the exact sign and zero (and rounds -v to exactly minus the rounding of v).
inline double edge_function_fixed(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p, int bits) {
  const double scale = std::ldexp(1.0, bits);
  const int64_t ax = int64_t(a.x * scale), ay = int64_t(a.y * scale), bx = int64_t(b.x * scale),
                by = int64_t(b.y * scale);
  const int64_t px = int64_t(p.x * scale), py = int64_t(p.y * scale);
  const int64_t dx = bx - ax, dy = by - ay, qx = px - ax, qy = py - ay;  // |coordinates| < 2^62: no overflow here
  long long m1, m2, e;
  if (!__builtin_mul_overflow(dx, qy, &m1) && !__builtin_mul_overflow(dy, qx, &m2) &&
      !__builtin_sub_overflow(m1, m2, &e))
    return double(e);
  return double(__int128(dx) * qy - __int128(dy) * qx);
}

// Plain single precision, evaluated from a as the edge is given: the neighbour across a shared edge evaluates
// it from its other end and rounds differently, so a pixel centre within rounding of the edge can be claimed
// by both triangles or by neither.
inline double edge_function_float(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  const float ax = float(a.x), ay = float(a.y), bx = float(b.x), by = float(b.y), px = float(p.x), py = float(p.y);
  return double((bx - ax) * (py - ay) - (by - ay) * (px - ax));
}

template <EdgeFunctions E>
inline double edge_value(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  if constexpr (E == EdgeFunctions::Float)
    return edge_function_float(a, b, p);
  else if constexpr (fixed_bits(E) > 0)
    return edge_function_fixed(a, b, p, fixed_bits(E));
  else
    return edge_function(a, b, p);
}

// coverage() of triangle_setup.h with the edge functions of E (t set up with the same E).
template <EdgeFunctions E>
inline Coverage coverage_as(const ScreenTriangle& t, const glm::dvec2& p) {
  Coverage c;
  const double sign = t.sign;
  c.e[0] = sign * edge_value<E>(t.s[1], t.s[2], p);
  c.e[1] = sign * edge_value<E>(t.s[2], t.s[0], p);
  c.e[2] = sign * edge_value<E>(t.s[0], t.s[1], p);
  c.inside = true;
  for (int i = 0; i < 3; ++i) c.inside = c.inside && (c.e[i] > 0 || (c.e[i] == 0 && t.tie_inside[i]));
  return c;
}

// The same, the arithmetic chosen at run time (tests, probes; the pixel loop picks coverage_as<E> once).
inline Coverage coverage(const ScreenTriangle& t, const glm::dvec2& p, EdgeFunctions e) {
  switch (e) {
    case EdgeFunctions::Float:
      return coverage_as<EdgeFunctions::Float>(t, p);
    case EdgeFunctions::Fixed4:
      return coverage_as<EdgeFunctions::Fixed4>(t, p);
    case EdgeFunctions::Fixed8:
      return coverage_as<EdgeFunctions::Fixed8>(t, p);
    case EdgeFunctions::Double:
      break;
  }
  return coverage(t, p);
}

}  // namespace rastray::raster
