// Real roots of a polynomial of degree <= 4 on an interval, by isolation then refinement: the roots
// of the derivative (found recursively) split the interval into pieces where the polynomial is
// monotone, each holding at most one root, found by bisection safeguarded Newton. A critical point
// where |p| is within the evaluation's rounding bound is reported as a (tangent, even) root, which a
// sign-change search alone would miss. Rolle's theorem does the isolating; the recursive use of
// derivatives for graphics follows C. Yuksel, "High-Performance Polynomial Root Finding for
// Graphics", HPG 2022. docs/stiff_cases.md, case 23.
#pragma once

namespace rastray::geometry {

inline constexpr int kMaxPolyDegree = 4;

// p(x) = c[0] + c[1] x + ... + c[n] x^n by Horner's rule.
double poly_eval(const double* c, int n, double x);
// The real roots of p (degree n <= 4, coefficients c[0..n]) in [lo, hi], ascending, into roots
// (room for n); returns their number. A root of multiplicity > 1 is reported once.
int polynomial_roots(const double* c, int n, double lo, double hi, double* roots);

}  // namespace rastray::geometry
