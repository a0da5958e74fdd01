// Double-double numbers: an unevaluated sum hi + lo of two doubles, |lo| <= ulp(hi) / 2, about 106 significant
// bits (T. J. Dekker, "A floating-point technique for extending the available precision", Numer. Math. 18,
// 1971; the accurate sum and the product as in Hida, Li & Bailey's QD library, 2001). Built on the exact
// Two-Sum and Two-Product of expansion.h, so like them it needs -ffp-contract=off. What the accuracy
// references polish a root in: 53 bits beyond a double, so the error they leave is far below the double's
// rounding even where a grazing ray multiplies it, at a few times a double's cost (no exact arithmetic).
#pragma once
#include <cmath>
#include <glm/glm.hpp>
#include <utility>

#include "common/geometry/expansion.h"

namespace rastray::geometry {

struct DoubleDouble {
  double hi = 0, lo = 0;
  DoubleDouble() = default;
  DoubleDouble(double v) : hi(v) {}  // NOLINT: a double is a double-double, exactly
  DoubleDouble(double h, double l) : hi(h), lo(l) {}
};
using DD = DoubleDouble;

inline DD operator-(const DD& a) { return {-a.hi, -a.lo}; }

// a + b to about 2^-106 relative (both parts summed exactly, then renormalized).
inline DD operator+(const DD& a, const DD& b) {
  double s, e, t, f;
  exact::two_sum(a.hi, b.hi, s, e);
  exact::two_sum(a.lo, b.lo, t, f);
  e += t;
  exact::fast_two_sum(s, e, s, e);
  e += f;
  exact::fast_two_sum(s, e, s, e);
  return {s, e};
}
inline DD operator-(const DD& a, const DD& b) { return a + (-b); }

inline DD operator*(const DD& a, const DD& b) {
  double p, e;
  exact::two_product(a.hi, b.hi, p, e);
  e += a.hi * b.lo + a.lo * b.hi;  // the cross terms, below the first product's rounding
  exact::fast_two_sum(p, e, p, e);
  return {p, e};
}

// a - b exactly (Two-Diff): the first step of every reference, the ray's origin into the shape's frame.
inline DD exact_difference(double a, double b) {
  DD d;
  exact::two_diff(a, b, d.hi, d.lo);
  return d;
}

using DDVec3 = DD[3];

inline DD dot(const DD (&a)[3], const DD (&b)[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The point o - c + t d of a ray, relative to c, each coordinate in double-double (o - c exact, t d to 2^-106).
inline void ray_point(const glm::dvec3& o, const glm::dvec3& c, const DD& t, const glm::dvec3& d, DD (&q)[3]) {
  for (int i = 0; i < 3; ++i) q[i] = exact_difference(o[i], c[i]) + t * DD(d[i]);
}

// Newton's method on f from t0, the step formed in double-double: f(t) returns {value in double-double,
// slope in double} (the slope's rounding slows the convergence a little, it does not move the root).
// Stops when the step is below 2^-60 of t; returns t0 when it does not converge within 8 steps or the root
// leaves (t_min, t_max), so a polish never makes a root worse than the root it was given.
template <class F>
double newton_polish(double t0, double t_min, double t_max, F f) {
  DD t(t0);
  for (int i = 0; i < 8; ++i) {
    const auto [value, slope] = f(t);
    if (!(slope != 0)) return t0;
    const double step = value.hi / slope;
    t = t - DD(step);
    if (!(std::abs(step) <= 0x1p-60 * std::abs(t.hi))) continue;
    return t.hi > t_min && t.hi < t_max ? t.hi : t0;
  }
  return t0;
}

}  // namespace rastray::geometry
