// Exact sums and products of doubles as floating-point expansions: a value held as a sum of doubles
// with non-overlapping mantissas, in increasing magnitude. After J. R. Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", Discrete & Computational Geometry
// 18(3), 1997 (Two-Sum, Two-Product, Grow-Expansion, Scale-Expansion). Exact under round-to-nearest,
// no FMA contraction (the .cpp builds with -ffp-contract=off) and no overflow or underflow.
#pragma once

namespace rastray::geometry::exact {

// Largest expansion the predicates here build (orient3d's exact sum has at most 96 components).
inline constexpr int kMaxExpansion = 192;

// x + y == a + b exactly, x = fl(a + b).
void two_sum(double a, double b, double& x, double& y);
// x + y == a - b exactly, x = fl(a - b).
void two_diff(double a, double b, double& x, double& y);
// x + y == a * b exactly, x = fl(a * b) (Dekker's split, no FMA needed).
void two_product(double a, double b, double& x, double& y);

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
