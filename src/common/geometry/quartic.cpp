#include "common/geometry/quartic.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rastray::geometry {

namespace {
// Real roots of x^2 + p x + q, by the formula that does not cancel (q / root for the smaller).
int quadratic_roots(double p, double q, double* roots) {
  double disc = p * p - 4 * q;
  if (disc < 0) return 0;
  double s = -0.5 * (p + std::copysign(std::sqrt(disc), p));
  if (s == 0) {
    roots[0] = 0;
    return 1;
  }
  roots[0] = s;
  roots[1] = q / s;
  return 2;
}
}  // namespace

int cubic_roots_closed_form(double a, double b, double c, double* roots) {
  // Depressed: x = y - a/3 gives y^3 + P y + Q.
  double P = b - a * a / 3, Q = 2 * a * a * a / 27 - a * b / 3 + c;
  double shift = -a / 3;
  double disc = Q * Q / 4 + P * P * P / 27;
  if (disc > 0) {  // one real root: Cardano
    double s = std::sqrt(disc);
    roots[0] = std::cbrt(-Q / 2 + s) + std::cbrt(-Q / 2 - s) + shift;
    return 1;
  }
  if (P == 0) {  // a triple root
    roots[0] = roots[1] = roots[2] = shift;
    return 3;
  }
  // Three real roots: y = 2 sqrt(-P/3) cos(phi/3 - 2 pi k / 3).
  double m = 2 * std::sqrt(-P / 3);
  double phi = std::acos(std::clamp(3 * Q / (P * m), -1.0, 1.0));
  for (int k = 0; k < 3; ++k) roots[k] = m * std::cos(phi / 3 - 2 * std::numbers::pi * k / 3) + shift;
  std::sort(roots, roots + 3);
  return 3;
}

int quartic_roots_closed_form(const double* c, double* roots) {
  // Monic x^4 + a x^3 + b x^2 + cc x + d, depressed by x = y - a/4: y^4 + p y^2 + q y + r.
  double a = c[3] / c[4], b = c[2] / c[4], cc = c[1] / c[4], d = c[0] / c[4];
  double shift = -a / 4;
  double p = b - 3 * a * a / 8;
  double q = a * a * a / 8 - a * b / 2 + cc;
  double r = -3 * a * a * a * a / 256 + a * a * b / 16 - a * cc / 4 + d;
  int n = 0;
  double y[4];
  if (q == 0) {  // biquadratic: z = y^2
    double z[2];
    int nz = quadratic_roots(p, r, z);
    for (int i = 0; i < nz; ++i)
      if (z[i] >= 0) y[n++] = std::sqrt(z[i]), y[n++] = -std::sqrt(z[i]);
  } else {
    // Ferrari: (y^2 + p/2 + m)^2 = 2m y^2 - q y + m^2 + m p + p^2/4 - r is a perfect square on the right
    // when 8 m^3 + 8 p m^2 + (2 p^2 - 8 r) m - q^2 = 0 (the resolvent cubic); take its largest root, > 0.
    double m3[3];
    int nm = cubic_roots_closed_form(p, p * p / 4 - r, -q * q / 8, m3);
    double m = m3[nm - 1];
    if (!(m > 0)) return 0;
    double s = std::sqrt(2 * m);
    int k = quadratic_roots(-s, p / 2 + m + q / (2 * s), y);
    k += quadratic_roots(s, p / 2 + m - q / (2 * s), y + k);
    n = k;
  }
  for (int i = 0; i < n; ++i) roots[i] = y[i] + shift;
  std::sort(roots, roots + n);
  return n;
}

}  // namespace rastray::geometry
