// Exact sums and products of doubles as floating-point expansions: a value held as a sum of doubles
// with non-overlapping mantissas, in increasing magnitude. After J. R. Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", Discrete & Computational Geometry
// 18(3), 1997 (Two-Sum, Two-Product, Grow-Expansion, Scale-Expansion). Exact under round-to-nearest,
// no FMA contraction (the .cpp builds with -ffp-contract=off) and no overflow or underflow.
#pragma once

namespace rastray::geometry::exact {

// Largest expansion the predicates here build (orient3d's exact sum has at most 96 components).
inline constexpr int kMaxExpansion = 192;

// The error-free kernels are inline (they sit in inner loops). A file that includes this header
// must be compiled without FMA contraction (-ffp-contract=off, as every rastray target is): a
// contracted a * b - c would no longer round the way Two-Product relies on.

// x + y == a + b exactly, x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  double b_virtual = x - a;  // the part of x that came from b
  double a_virtual = x - b_virtual;
  y = (a - a_virtual) + (b - b_virtual);  // what rounding lost from each operand
}

// x + y == a - b exactly, x = fl(a - b).
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  double b_virtual = a - x;
  double a_virtual = x + b_virtual;
  y = (a - a_virtual) + (b_virtual - b);
}

// |a| >= |b| or a == 0: x + y == a + b exactly, cheaper than two_sum.
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

// a == hi + lo with each half at most 26 significant bits, so half-products are exact.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  double c = kSplitter * a;
  double big = c - a;
  hi = c - big;
  lo = a - hi;
}

// x + y == a * b exactly, x = fl(a * b) (Dekker's split, no FMA needed).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  // Subtract the exact partial products from x, largest first: what remains is the rounding error.
  double err1 = x - ahi * bhi;
  double err2 = err1 - alo * bhi;
  double err3 = err2 - ahi * blo;
  y = alo * blo - err3;
}

// a * b - c * d within about 2 ulps, however much the products cancel (Kahan's difference of
// products, with Dekker's Two-Product in place of an FMA).
inline double difference_of_products(double a, double b, double c, double d) {
  double x1, y1, x2, y2;
  two_product(a, b, x1, y1);  // a b == x1 + y1
  two_product(c, d, x2, y2);  // c d == x2 + y2
  return (x1 - x2) + (y1 - y2);
}

// h = e + b, zeros removed; returns the length of h (at most elen + 1). h may not alias e.
int grow_expansion(int elen, const double* e, double b, double* h);
// h = e + f (repeated Grow-Expansion), zeros removed; returns the length (at most elen + flen).
int expansion_sum(int elen, const double* e, int flen, const double* f, double* h);
// h = e * b, zeros removed; returns the length (at most 2 elen). h may not alias e.
int scale_expansion(int elen, const double* e, double b, double* h);
// Sign of an expansion: the sign of its largest (last non-zero) component.
int expansion_sign(int elen, const double* e);
// The expansion's value rounded (approximately) to one double.
double expansion_estimate(int elen, const double* e);

}  // namespace rastray::geometry::exact
