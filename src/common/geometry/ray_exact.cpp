#include "common/geometry/ray_exact.h"

#include <cmath>
#include <vector>

#include "common/geometry/expansion.h"

namespace rastray::geometry {

namespace {

// An exact value as a floating-point expansion of any length (these run only where a filter gave up).
using Expansion = std::vector<double>;

Expansion grow(const Expansion& e, double b) {
  Expansion h(e.size() + 1);
  h.resize(exact::grow_expansion(int(e.size()), e.data(), b, h.data()));
  return h;
}

Expansion add(Expansion e, const Expansion& f) {
  for (double b : f) e = grow(e, b);
  return e;
}

Expansion scale(const Expansion& e, double b) {
  Expansion h(2 * e.size() + 1);
  h.resize(exact::scale_expansion(int(e.size()), e.data(), b, h.data()));
  return h;
}

Expansion negate(Expansion e) {
  for (double& x : e) x = -x;
  return e;
}

// Shewchuk's Compress: the same value in as few components as its bits need.
Expansion compress(const Expansion& e) {
  if (e.empty()) return {0.0};
  Expansion h(e.size());
  int bottom = int(e.size()) - 1;
  double q = e[bottom];
  for (int i = bottom - 1; i >= 0; --i) {
    double sum, err;
    exact::fast_two_sum(q, e[i], sum, err);
    if (err != 0) {
      h[bottom--] = sum;
      q = err;
    } else {
      q = sum;
    }
  }
  int top = 0;
  for (int i = bottom + 1; i < int(e.size()); ++i) {
    double sum, err;
    exact::fast_two_sum(h[i], q, sum, err);
    if (err != 0) h[top++] = err;
    q = sum;
  }
  h[top++] = q;
  h.resize(top);
  return h;
}

Expansion product(const Expansion& e, const Expansion& f) {
  Expansion acc{0.0};
  for (double b : f) acc = compress(add(acc, scale(e, b)));
  return acc;
}

int sign_of(const Expansion& e) { return exact::expansion_sign(int(e.size()), e.data()); }

// a b - c d exactly (four components).
Expansion minor(double a, double b, double c, double d) {
  double x1, y1, x2, y2;
  exact::two_product(a, b, x1, y1);
  exact::two_product(-c, d, x2, y2);
  return grow(grow({y1, x1}, y2), x2);
}

// det[p, q, r] = p . (q x r), exactly.
Expansion det3(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
  Expansion x = scale(minor(q.y, r.z, q.z, r.y), p.x);
  Expansion y = scale(minor(q.z, r.x, q.x, r.z), p.y);
  Expansion z = scale(minor(q.x, r.y, q.y, r.x), p.z);
  return compress(add(add(x, y), z));
}

// det[a - o, b - o, d] = det[a, b, d] - det[a, o, d] - det[o, b, d] (multilinear; det[o, o, d] = 0).
Expansion edge_det(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b) {
  return compress(add(det3(a, b, d), negate(add(det3(a, o, d), det3(o, b, d)))));
}

// det[a - o, b - o, c - o] = det[a,b,c] - det[o,b,c] - det[a,o,c] - det[a,b,o]: n . (a - o), n = (b-a) x (c-a).
Expansion plane_numerator(const glm::dvec3& o, const TrianglePoints& t) {
  Expansion minus = add(add(det3(o, t[1], t[2]), det3(t[0], o, t[2])), det3(t[0], t[1], o));
  return compress(add(det3(t[0], t[1], t[2]), negate(minus)));
}

// det[b - a, c - a, d] = det[a, b, d] + det[b, c, d] + det[c, a, d]: n . d.
Expansion plane_denominator(const glm::dvec3& d, const TrianglePoints& t) {
  return compress(add(add(det3(t[0], t[1], d), det3(t[1], t[2], d)), det3(t[2], t[0], d)));
}

constexpr double kU = 0x1p-53;  // unit roundoff
// |computed - exact| <= kOrientationBound * permanent for the double evaluation below (7 roundings deep;
// twice that for the permanent's own rounding and headroom).
constexpr double kOrientationBound = 16 * kU;

}  // namespace

int ray_edge_orientation(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b) {
  glm::dvec3 p = a - o, q = b - o;
  double x = q.y * d.z - q.z * d.y, y = q.z * d.x - q.x * d.z, z = q.x * d.y - q.y * d.x;
  double det = p.x * x + p.y * y + p.z * z;  // det[p, q, d] = p . (q x d)
  double permanent = std::abs(p.x) * (std::abs(q.y * d.z) + std::abs(q.z * d.y)) +
                     std::abs(p.y) * (std::abs(q.z * d.x) + std::abs(q.x * d.z)) +
                     std::abs(p.z) * (std::abs(q.x * d.y) + std::abs(q.y * d.x));
  double bound = kOrientationBound * permanent;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return sign_of(edge_det(o, d, a, b));
}

int ray_edge_side(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b) {
  if (int s = ray_edge_orientation(ray.origin, ray.dir, a, b)) return s;
  if (int s = ray_edge_orientation(ray.origin, ray.tie_first, a, b)) return s;
  return ray_edge_orientation(ray.origin, ray.tie_second, a, b);
}

bool ray_crosses_triangle(const Ray& ray, const TrianglePoints& tri) {
  // As the watertight test names them: u for edge c -> b, v for a -> c, w for b -> a.
  int u = ray_edge_side(ray, tri[2], tri[1]);
  int v = ray_edge_side(ray, tri[0], tri[2]);
  int w = ray_edge_side(ray, tri[1], tri[0]);
  return u != 0 && u == v && v == w;
}

int compare_plane_hits(const Ray& ray, const TrianglePoints& tri1, const TrianglePoints& tri2) {
  // t_k = num_k / den_k; t1 - t2 has the sign of (num1 den2 - num2 den1) den1 den2.
  Expansion num1 = plane_numerator(ray.origin, tri1), den1 = plane_denominator(ray.dir, tri1);
  Expansion num2 = plane_numerator(ray.origin, tri2), den2 = plane_denominator(ray.dir, tri2);
  int s = sign_of(compress(add(product(num1, den2), negate(product(num2, den1)))));
  return s * sign_of(den1) * sign_of(den2);
}

}  // namespace rastray::geometry
