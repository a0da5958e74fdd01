#include "common/geometry/expansion.h"

namespace rastray::geometry::exact {

void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  double b_virtual = x - a;  // the part of x that came from b
  double a_virtual = x - b_virtual;
  y = (a - a_virtual) + (b - b_virtual);  // what rounding lost from each operand
}

void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  double b_virtual = a - x;
  double a_virtual = x + b_virtual;
  y = (a - a_virtual) + (b_virtual - b);
}

namespace {
// a == hi + lo with each half at most 26 significant bits, so half-products are exact.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  double c = kSplitter * a;
  double big = c - a;
  hi = c - big;
  lo = a - hi;
}

// |a| >= |b| or a == 0: x + y == a + b exactly, cheaper than two_sum.
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}
}  // namespace

void two_product(double a, double b, double& x, double& y) {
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

int grow_expansion(int elen, const double* e, double b, double* h) {
  double q = b;
  int n = 0;
  for (int i = 0; i < elen; ++i) {
    double sum, err;
    two_sum(q, e[i], sum, err);  // carry q upward, leave the exact low part behind
    q = sum;
    if (err != 0) h[n++] = err;
  }
  if (q != 0 || n == 0) h[n++] = q;
  return n;
}

int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) {
  double a[kMaxExpansion], b[kMaxExpansion];
  int n = elen;
  for (int i = 0; i < elen; ++i) a[i] = e[i];
  double* cur = a;
  double* next = b;
  for (int j = 0; j < flen; ++j) {
    n = grow_expansion(n, cur, f[j], next);
    double* t = cur;
    cur = next;
    next = t;
  }
  for (int i = 0; i < n; ++i) h[i] = cur[i];
  return n;
}

int scale_expansion(int elen, const double* e, double b, double* h) {
  if (elen == 0) {
    h[0] = 0;
    return 1;
  }
  int n = 0;
  double q, lo;
  two_product(e[0], b, q, lo);
  if (lo != 0) h[n++] = lo;
  for (int i = 1; i < elen; ++i) {
    double p_hi, p_lo, sum, err;
    two_product(e[i], b, p_hi, p_lo);
    two_sum(q, p_lo, sum, err);  // fold the product's low part into the running carry
    if (err != 0) h[n++] = err;
    fast_two_sum(p_hi, sum, q, err);  // p_hi dominates the carry (non-overlapping input)
    if (err != 0) h[n++] = err;
  }
  if (q != 0 || n == 0) h[n++] = q;
  return n;
}

int expansion_sign(int elen, const double* e) {
  for (int i = elen - 1; i >= 0; --i) {
    if (e[i] > 0) return 1;
    if (e[i] < 0) return -1;
  }
  return 0;
}

double expansion_estimate(int elen, const double* e) {
  double s = 0;
  for (int i = 0; i < elen; ++i) s += e[i];
  return s;
}

}  // namespace rastray::geometry::exact
