#include "common/geometry/circles.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/expansion.h"

namespace rastray::geometry {

namespace {
constexpr double kEps = 0x1p-53;

// Adds sign * (hi + lo)^2, exactly, to the expansion acc (length n); returns the new length.
int add_square(double hi, double lo, double sign, double* acc, int n, double* tmp) {
  double terms[6];
  exact::two_product(hi, hi, terms[1], terms[0]);  // hi^2
  exact::two_product(hi, 2 * lo, terms[3], terms[2]);  // 2 hi lo (doubling is exact)
  exact::two_product(lo, lo, terms[5], terms[4]);  // lo^2
  for (double t : terms) {
    n = exact::grow_expansion(n, acc, sign * t, tmp);
    std::copy(tmp, tmp + n, acc);
  }
  return n;
}

// Sign of sum_i (c1_i - c2_i)^2 - (r1 + r2)^2 for N coordinates, inputs already scaled.
template <int N>
int overlap_sign(const double* c1, const double* c2, double r1, double r2) {
  // Filter: first-order error of the double evaluation is <= 6 eps (S + R^2) (each difference and
  // product one rounding, N - 1 + 1 additions); 8 eps leaves room for second-order terms.
  double s = 0;
  for (int i = 0; i < N; ++i) {
    double d = c1[i] - c2[i];
    s += d * d;
  }
  double r = r1 + r2, rr = r * r;
  double value = s - rr;
  double bound = 8 * kEps * (s + rr);
  if (value > bound) return 1;
  if (-value > bound) return -1;
  // Exact: the squared differences and -(r1 + r2)^2 as one expansion (at most 6 N + 7 terms).
  double acc[32] = {0}, tmp[32];
  int n = 1;
  double hi, lo;
  for (int i = 0; i < N; ++i) {
    exact::two_diff(c1[i], c2[i], hi, lo);  // c1 - c2 == hi + lo
    n = add_square(hi, lo, 1.0, acc, n, tmp);
  }
  exact::two_sum(r1, r2, hi, lo);  // r1 + r2 == hi + lo
  n = add_square(hi, lo, -1.0, acc, n, tmp);
  return exact::expansion_sign(n, acc);
}

// A power of two that brings the largest magnitude near 1 when it is huge or tiny, else 1.
double scale_for(double biggest) {
  if (biggest > 0x1p500 || (biggest < 0x1p-500 && biggest > 0)) {
    int e;
    std::frexp(biggest, &e);
    return std::ldexp(1.0, -e);
  }
  return 1.0;
}
}  // namespace

bool circles_overlap(const glm::dvec2& c1, double r1, const glm::dvec2& c2, double r2) {
  double big = std::max({std::abs(c1.x), std::abs(c1.y), std::abs(c2.x), std::abs(c2.y), r1, r2});
  double k = scale_for(big);
  double a[2] = {c1.x * k, c1.y * k}, b[2] = {c2.x * k, c2.y * k};
  return overlap_sign<2>(a, b, r1 * k, r2 * k) <= 0;
}

bool spheres_overlap(const glm::dvec3& c1, double r1, const glm::dvec3& c2, double r2) {
  double big = std::max(
      {std::abs(c1.x), std::abs(c1.y), std::abs(c1.z), std::abs(c2.x), std::abs(c2.y), std::abs(c2.z), r1, r2});
  double k = scale_for(big);
  double a[3] = {c1.x * k, c1.y * k, c1.z * k}, b[3] = {c2.x * k, c2.y * k, c2.z * k};
  return overlap_sign<3>(a, b, r1 * k, r2 * k) <= 0;
}

bool circles_overlap_naive(const glm::vec2& c1, float r1, const glm::vec2& c2, float r2) {
  glm::vec2 d = c1 - c2;
  float r = r1 + r2;
  return glm::dot(d, d) <= r * r;
}

}  // namespace rastray::geometry
