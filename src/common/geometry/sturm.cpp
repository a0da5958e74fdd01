#include "common/geometry/sturm.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/polynomial.h"

namespace rastray::geometry {

namespace {

struct Poly {
  double c[kMaxPolyDegree + 1] = {};
  int n = -1;  // degree; -1: the zero polynomial
};

// Drop leading terms that are rounding noise next to the largest (relative 1e-12): a remainder that should be
// exactly zero comes out tiny, and dividing by it would make the rest of the sequence garbage. Terms, not
// coefficients: c_i x^i at x = `reach`, the interval's farthest point, so the test does not depend on the unit
// of x (coefficients of a quartic in a length span 4 orders of the unit per degree: at a scale of 1e6 the
// leading one, 1e-24 of the constant, was dropped and the quartic lost its roots).
void trim(Poly& p, double reach) {
  double scale = 0, power = 1;
  for (int i = 0; i <= p.n; ++i, power *= reach) scale = std::max(scale, std::abs(p.c[i]) * power);
  while (p.n >= 0 && std::abs(p.c[p.n]) * std::pow(reach, p.n) <= 1e-12 * scale) --p.n;
}

// -(a mod b): the next member of the sequence.
Poly negated_remainder(Poly a, const Poly& b, double reach) {
  for (int k = a.n - b.n; k >= 0; --k) {
    double f = a.c[b.n + k] / b.c[b.n];
    for (int i = 0; i <= b.n; ++i) a.c[i + k] -= f * b.c[i];
    a.c[b.n + k] = 0;
  }
  a.n = b.n - 1;
  for (int i = 0; i <= a.n; ++i) a.c[i] = -a.c[i];
  trim(a, reach);
  return a;
}

struct Sequence {
  Poly p[kMaxPolyDegree + 1];
  int count = 0;

  // Sign changes along the sequence at x, zeros skipped.
  int changes(double x) const {
    int v = 0, last = 0;
    for (int k = 0; k < count; ++k) {
      double y = poly_eval(p[k].c, p[k].n, x);
      int s = (y > 0) - (y < 0);
      if (s != 0 && last != 0 && s != last) ++v;
      if (s != 0) last = s;
    }
    return v;
  }
};

Sequence sturm_sequence(const double* c, int n, double reach) {
  Sequence s;
  Poly& p0 = s.p[0];
  for (int i = 0; i <= n; ++i) p0.c[i] = c[i];
  p0.n = n;
  trim(p0, reach);
  s.count = 1;
  if (p0.n < 1) return s;
  Poly& p1 = s.p[1];
  for (int i = 1; i <= p0.n; ++i) p1.c[i - 1] = i * p0.c[i];  // the derivative
  p1.n = p0.n - 1;
  s.count = 2;
  while (s.p[s.count - 1].n > 0 && s.count <= kMaxPolyDegree) {
    Poly r = negated_remainder(s.p[s.count - 2], s.p[s.count - 1], reach);
    if (r.n < 0) break;  // a common factor (a multiple root): the sequence ends at the gcd
    s.p[s.count++] = r;
  }
  return s;
}

// The root of q in [a, b] where q changes sign, to within tol: Newton where it stays inside, else bisection.
double refine(const Poly& q, double a, double b, double tol, int& steps) {
  double fa = poly_eval(q.c, q.n, a);
  double dc[kMaxPolyDegree];
  for (int i = 1; i <= q.n; ++i) dc[i - 1] = i * q.c[i];
  double x = 0.5 * (a + b);
  while (b - a > tol) {
    ++steps;
    double fx = poly_eval(q.c, q.n, x);
    if (fx == 0) return x;
    if ((fx < 0) == (fa < 0))
      a = x, fa = fx;
    else
      b = x;
    double slope = poly_eval(dc, q.n - 1, x);
    double newton = slope != 0 ? x - fx / slope : a;
    x = newton > a && newton < b ? newton : 0.5 * (a + b);  // Newton inside the bracket, else its middle
    if (steps > 400) break;
  }
  return x;
}

}  // namespace

int sturm_roots(const double* c, int n, double lo, double hi, double tolerance, double* roots, int* steps) {
  if (!(lo <= hi)) return 0;
  const double reach = std::max(std::abs(lo), std::abs(hi));
  Sequence seq = sturm_sequence(c, n, reach > 0 && std::isfinite(reach) ? reach : 1.0);
  if (seq.p[0].n < 1) return 0;
  Poly derivative = seq.p[1];
  int found = 0, work = 0;
  double tol = std::max(tolerance, 4 * 0x1p-52 * std::max(std::abs(lo), std::abs(hi)));
  struct Span {
    double a, b;
    int va, vb;
  };
  Span stack[64];
  int top = 0;
  // (lo - tiny, hi]: a root exactly at lo is counted too.
  double start = lo - tol;
  stack[top++] = {start, hi, seq.changes(start), seq.changes(hi)};
  while (top > 0) {
    Span s = stack[--top];
    int k = s.va - s.vb;
    if (k <= 0) continue;
    if (k == 1 || s.b - s.a <= tol || top >= 62) {
      const Poly& p = seq.p[0];
      double fa = poly_eval(p.c, p.n, s.a), fb = poly_eval(p.c, p.n, s.b);
      // A sign change of p brackets the root; without one it is a double root, where p' changes sign.
      double x = (fa < 0) != (fb < 0) ? refine(p, s.a, s.b, tol, work) : refine(derivative, s.a, s.b, tol, work);
      if (found < n) roots[found++] = std::clamp(x, lo, hi);
      continue;
    }
    ++work;
    double m = 0.5 * (s.a + s.b);
    int vm = seq.changes(m);
    stack[top++] = {m, s.b, vm, s.vb};  // the far half below, so the near one comes out first
    stack[top++] = {s.a, m, s.va, vm};
  }
  std::sort(roots, roots + found);
  if (steps) *steps += work;
  return found;
}

}  // namespace rastray::geometry
