#include "common/geometry/ray_sphere.h"

#include <cmath>
#include <utility>

#include "common/geometry/expansion.h"

namespace rastray::geometry {

namespace {
// sum_i x_i y_i as accurately as if computed in twice the precision, then rounded (Ogita, Rump &
// Oishi, "Accurate Sum and Dot Product", SIAM J. Sci. Comput. 26(6), 2005, algorithm Dot2).
// Returns the result unevaluated, hi + lo, for callers that add more to it.
template <int N>
void dot2(const double (&x)[N], const double (&y)[N], double& hi, double& lo) {
  double p, s;
  exact::two_product(x[0], y[0], p, s);
  for (int i = 1; i < N; ++i) {
    double h, r, q;
    exact::two_product(x[i], y[i], h, r);
    exact::two_sum(p, h, p, q);
    s += q + r;  // the rounding errors, summed plainly: they are tiny
  }
  exact::two_sum(p, s, hi, lo);
}
template <int N>
double dot2(const double (&x)[N], const double (&y)[N]) {
  double hi, lo;
  dot2(x, y, hi, lo);
  return hi;
}

// (nh + nl) / (dh + dl) to about half an ulp: one Newton correction of the double quotient.
double divide(double nh, double nl, double dh, double dl) {
  double t = nh / dh, p, e;
  exact::two_product(t, dh, p, e);  // t dh == p + e exactly
  double rem = (((nh - p) - e) + nl) - t * dl;  // nh - p is exact (Sterbenz): p is within an ulp of nh
  return t + rem / dh;
}
}  // namespace

std::optional<glm::dvec2> ray_sphere_roots(const Ray& ray, const glm::dvec3& center, double radius) {
  const glm::dvec3& d = ray.dir;
  const double r = radius;
  // f = origin - centre kept exactly as fh + fl: its rounding would move the line by eps |f|.
  glm::dvec3 fh, fl;
  for (int i = 0; i < 3; ++i) exact::two_diff(ray.origin[i], center[i], fh[i], fl[i]);
  double a, a_lo;
  dot2<3>({d.x, d.y, d.z}, {d.x, d.y, d.z}, a, a_lo);
  if (a == 0) return std::nullopt;
  // The low parts fl enter as plain products: their rounding is eps times something below an ulp.
  double b, b_lo;  // half the linear coefficient, b + b_lo
  dot2<3>({fh.x, fh.y, fh.z}, {d.x, d.y, d.z}, b, b_lo);
  b_lo += glm::dot(fl, d);
  double c, c_lo;  // |f|^2 - r^2
  dot2<4>({fh.x, fh.y, fh.z, -r}, {fh.x, fh.y, fh.z, r}, c, c_lo);
  c_lo += 2 * glm::dot(fh, fl);
  // Hearn-Baker: (b^2 - ac) / a = r^2 - l^2 with l = |f x d| / |d| the centre's distance from the line,
  // so the discriminant never subtracts two numbers of size |f|^2. f x d cancels when |f| >> l: each
  // component is an accurate difference of products, else its error eps |f| |d| would cost
  // l / sqrt(disc) ulps near the silhouette.
  glm::dvec3 fxd = glm::cross(fl, d);
  fxd.x += exact::difference_of_products(fh.y, d.z, fh.z, d.y);
  fxd.y += exact::difference_of_products(fh.z, d.x, fh.x, d.z);
  fxd.z += exact::difference_of_products(fh.x, d.y, fh.y, d.x);
  double l = std::sqrt(glm::dot(fxd, fxd) / a);
  double disc = (r - l) * (r + l);  // r^2 - l^2 without squaring away the difference
  if (disc < 0) return std::nullopt;
  // Stable: b and the root add, never cancel; b's low part joins after the main sum.
  double sum, sum_lo;
  exact::two_sum(b, std::copysign(std::sqrt(a * disc), b), sum, sum_lo);
  double q, q_lo;
  exact::two_sum(-sum, -(sum_lo + b_lo), q, q_lo);
  // Far root q / a, near root c / q (Vieta), each divided in double-double: ~half an ulp each.
  double t0 = q != 0 ? divide(c, c_lo, q, q_lo) : 0.0, t1 = divide(q, q_lo, a, a_lo);
  if (t0 > t1) std::swap(t0, t1);
  return glm::dvec2(t0, t1);
}

std::optional<glm::dvec2> ray_sphere_roots_fast(const Ray& ray, const glm::dvec3& center, double radius) {
  glm::dvec3 f = ray.origin - center;
  double a = glm::dot(ray.dir, ray.dir);
  if (a == 0) return std::nullopt;
  double b = glm::dot(f, ray.dir);  // half the linear coefficient
  double c = glm::dot(f, f) - radius * radius;
  glm::dvec3 perp = f - (b / a) * ray.dir;  // f minus its projection on d: the closest approach
  double disc = radius * radius - glm::dot(perp, perp);  // Hearn-Baker: (b^2 - ac)/a without cancellation
  if (disc < 0) return std::nullopt;
  double q = -(b + std::copysign(std::sqrt(a * disc), b));  // stable: b and the root add, never cancel
  double t0 = q != 0 ? c / q : 0.0, t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);
  return glm::dvec2(t0, t1);
}

std::optional<double> ray_sphere(const Ray& ray, const glm::dvec3& center, double radius, double t_min, double t_max) {
  auto roots = ray_sphere_roots(ray, center, radius);
  if (!roots) return std::nullopt;
  if (roots->x > t_min && roots->x < t_max) return roots->x;
  if (roots->y > t_min && roots->y < t_max) return roots->y;
  return std::nullopt;
}

}  // namespace rastray::geometry
