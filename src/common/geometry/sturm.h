// Real roots of a polynomial (degree <= 4) on an interval by a Sturm sequence: p0 = p, p1 = p', and
// p(k+1) = -(p(k-1) mod p(k)). The number of distinct roots in (a, b] is V(a) - V(b), V(x) the number of
// sign changes along the sequence at x (Sturm, 1829). Bisect until each interval holds one root, then
// refine it by bisection-safeguarded Newton to the tolerance. A double root (tangent ray) has no sign change
// of p to bisect on, but the sequence still counts it; it is then found as the root of p'.
#pragma once

namespace rastray::geometry {

// The distinct real roots of c[0] + ... + c[n] x^n (n <= 4) in [lo, hi], ascending, each to within
// `tolerance` (absolute); returns their number. `steps`, when given, gains the bisections and Newton steps.
int sturm_roots(const double* c, int n, double lo, double hi, double tolerance, double* roots, int* steps = nullptr);

}  // namespace rastray::geometry
