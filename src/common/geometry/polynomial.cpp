#include "common/geometry/polynomial.h"

#include <cmath>

namespace rastray::geometry {

namespace {
constexpr double kEps = 0x1p-53;

// Horner's rule with its a-priori error bound: |computed - exact| <= gamma(2n) sum |c_i| |x|^i;
// the bound returned is twice that (4 n eps), leaving room for the coefficients' own rounding.
double eval_with_bound(const double* c, int n, double x, double& bound) {
  double p = c[n], m = std::abs(c[n]), ax = std::abs(x);
  for (int i = n - 1; i >= 0; --i) {
    p = p * x + c[i];
    m = m * ax + std::abs(c[i]);
  }
  bound = 4 * n * kEps * m;
  return p;
}

bool opposite(double a, double b) { return (a < 0 && b > 0) || (a > 0 && b < 0); }

// The root of the monotone p in (lo, hi), given p(lo), p(hi) of opposite signs.
double refine(const double* c, const double* dc, int n, double lo, double hi, double flo) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    double fx = poly_eval(c, n, x);
    if (fx == 0) return x;
    if (opposite(fx, flo))
      hi = x;  // keep the bracket around the sign change
    else
      lo = x, flo = fx;
    double d = poly_eval(dc, n - 1, x);
    double xn = d != 0 ? x - fx / d : lo - 1;  // Newton, unless it leaves the bracket
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (xn == x || hi - lo <= 2 * kEps * std::abs(x)) return xn;
    x = xn;
  }
  return x;
}
}  // namespace

double poly_eval(const double* c, int n, double x) {
  double p = c[n];
  for (int i = n - 1; i >= 0; --i) p = p * x + c[i];
  return p;
}

int polynomial_roots(const double* c, int n, double lo, double hi, double* roots) {
  while (n > 0 && c[n] == 0) --n;  // true degree
  if (n <= 0 || !(lo <= hi)) return 0;
  if (n == 1) {
    double x = -c[0] / c[1];
    if (x >= lo && x <= hi) roots[0] = x;
    return x >= lo && x <= hi ? 1 : 0;
  }
  // Isolate: the derivative's roots cut [lo, hi] into monotone pieces.
  double dc[kMaxPolyDegree];
  for (int i = 1; i <= n; ++i) dc[i - 1] = i * c[i];
  double pts[kMaxPolyDegree + 1];
  pts[0] = lo;
  int np = 1 + polynomial_roots(dc, n - 1, lo, hi, pts + 1);
  pts[np++] = hi;
  double val[kMaxPolyDegree + 1], bound[kMaxPolyDegree + 1];
  for (int i = 0; i < np; ++i) val[i] = eval_with_bound(c, n, pts[i], bound[i]);
  int count = 0;
  auto add = [&](double x) {
    if (count == 0 || x > roots[count - 1]) roots[count++] = x;  // a double root is reported once
  };
  for (int i = 0; i < np; ++i) {
    bool critical = i > 0 && i + 1 < np;
    if (val[i] == 0) {
      add(pts[i]);
    } else if (critical && std::abs(val[i]) <= bound[i] && !opposite(val[i - 1], val[i]) &&
               !opposite(val[i], val[i + 1])) {
      add(pts[i]);  // a tangent root: an extremum that touches zero within rounding
    }
    if (i + 1 < np && opposite(val[i], val[i + 1])) add(refine(c, dc, n, pts[i], pts[i + 1], val[i]));
  }
  return count;
}

}  // namespace rastray::geometry
