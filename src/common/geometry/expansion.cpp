#include "common/geometry/expansion.h"

namespace rastray::geometry::exact {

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
