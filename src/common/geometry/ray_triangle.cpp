#include "common/geometry/ray_triangle.h"

#include <cmath>
#include <array>
#include <type_traits>
#include <utility>

#include "common/geometry/ray_exact.h"

namespace rastray::geometry {

namespace {
template <class Real>
using V3 = glm::vec<3, Real>;

// Strict inside of [t_min, t_max]; NaN fails every comparison and so never hits.
inline bool in_range(double t, double t_min, double t_max) { return t > t_min && t < t_max; }
}  // namespace

template <class Real>
std::optional<TriangleHit> ray_triangle_planar(const Ray& ray, const glm::dvec3& p0d, const glm::dvec3& p1d,
                                               const glm::dvec3& p2d, double t_min, double t_max) {
  V3<Real> o(ray.origin), d(ray.dir), p0(p0d), e1 = V3<Real>(p1d) - p0, e2 = V3<Real>(p2d) - p0;
  V3<Real> n = glm::cross(e1, e2);
  Real n_dot_d = glm::dot(n, d);
  if (n_dot_d == Real(0)) return std::nullopt;  // ray parallel to the plane
  Real t = glm::dot(n, p0 - o) / n_dot_d;  // plane n.(x - p0) = 0 at x = o + t d
  if (!in_range(double(t), t_min, t_max)) return std::nullopt;
  V3<Real> w = o + t * d - p0;  // the hit in the plane's coordinates (origin p0, axes e1, e2)
  Real d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
  Real d20 = glm::dot(w, e1), d21 = glm::dot(w, e2);
  Real denom = d00 * d11 - d01 * d01;  // Gram determinant: zero for a degenerate triangle
  if (denom == Real(0)) return std::nullopt;
  Real b1 = (d11 * d20 - d01 * d21) / denom;
  Real b2 = (d00 * d21 - d01 * d20) / denom;
  if (b1 < 0 || b2 < 0 || b1 + b2 > 1) return std::nullopt;  // negative barycentric: outside
  return TriangleHit{double(t), double(b1), double(b2)};
}

template <class Real>
std::optional<TriangleHit> ray_triangle_moller(const Ray& ray, const glm::dvec3& p0d, const glm::dvec3& p1d,
                                               const glm::dvec3& p2d, double t_min, double t_max) {
  V3<Real> o(ray.origin), d(ray.dir), p0(p0d), e1 = V3<Real>(p1d) - p0, e2 = V3<Real>(p2d) - p0;
  V3<Real> p = glm::cross(d, e2);
  Real det = glm::dot(e1, p);  // det [-d, e1, e2]
  // Parallel or degenerate: only det == 0 is rejected, no absolute epsilon (docs/stiff_cases.md, case 14).
  if (det == Real(0)) return std::nullopt;
  Real inv_det = Real(1) / det;
  V3<Real> s = o - p0;
  Real b1 = glm::dot(s, p) * inv_det;  // Cramer's rule for b1
  if (b1 < 0 || b1 > 1) return std::nullopt;
  V3<Real> q = glm::cross(s, e1);
  Real b2 = glm::dot(d, q) * inv_det;
  if (b2 < 0 || b1 + b2 > 1) return std::nullopt;
  Real t = glm::dot(e2, q) * inv_det;
  if (!in_range(double(t), t_min, t_max)) return std::nullopt;
  return TriangleHit{double(t), double(b1), double(b2)};
}

namespace {
// det[p, q, r] = (p x q) . r in the permuted axes (kx, ky, kz).
inline double det3(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r, int kx, int ky, int kz) {
  return (p[ky] * q[kz] - p[kz] * q[ky]) * r[kx] + (p[kz] * q[kx] - p[kx] * q[kz]) * r[ky] +
         (p[kx] * q[ky] - p[ky] * q[kx]) * r[kz];
}

// The tie rule: an edge value of exactly zero means the ray passes through the edge p -> q (vertices
// relative to the origin). An edge value is det[p, q, dir] / dir_z, so nudging dir by e * first + e^2 * second
// changes it by e det[p, q, first] / dir_z (or, when that is zero, by e^2 det[p, q, second] / dir_z).
// The ray keeps the edge when the nudged value has the sign of the inside, inside_sign.
inline bool tie_inside(const glm::dvec3& p, const glm::dvec3& q, const Ray& ray, int kx, int ky, int kz,
                       double inside_sign) {
  double dz_sign = ray.dir[kz] < 0 ? -1.0 : 1.0;
  double nudge = det3(p, q, ray.tie_first, kx, ky, kz) * dz_sign;
  if (nudge == 0) nudge = det3(p, q, ray.tie_second, kx, ky, kz) * dz_sign;
  return nudge * inside_sign > 0;
}

// The hit from the three edge values: scaled distance T = u az + v bz + w cz (az = sz a_z), compared with
// t times |det| without dividing; then t and the barycentrics.
inline std::optional<TriangleHit> finish_watertight(glm::dvec3 edges, double det, glm::dvec3 scaled_z, double t_min,
                                                    double t_max) {
  const double u = edges[0], v = edges[1], w = edges[2];
  double t_scaled = u * scaled_z[0] + v * scaled_z[1] + w * scaled_z[2];
  double abs_det = std::abs(det), signed_t = det < 0 ? -t_scaled : t_scaled;
  if (!(signed_t > t_min * abs_det && signed_t < t_max * abs_det)) return std::nullopt;
  double inv_det = 1.0 / det;
  return TriangleHit{t_scaled * inv_det, v * inv_det, w * inv_det};
}

// The watertight test's frame for one ray: axes (kx, ky, kz) and shear (sx, sy).
struct ShearFrame {
  glm::ivec3 axes;
  glm::dvec2 shear;
};

// The inside test in double with exact sides where rounding could flip one: p the vertices, rel the same
// relative to the origin, edges the sheared edge values (u, v, w). False: the ray misses.
bool edges_decided_exactly(const Ray& ray, const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec3, 3>& rel,
                           const ShearFrame& f, glm::dvec3 edges) {
  const glm::ivec3 axes = f.axes;
  const glm::dvec2 shear = f.shear;
  const double det = edges[0] + edges[1] + edges[2];
  glm::dvec3 mx, my;
  for (int k = 0; k < 3; ++k) {
    mx[k] = std::abs(rel[k][axes.x]) + std::abs(shear.x * rel[k][axes.z]);
    my[k] = std::abs(rel[k][axes.y]) + std::abs(shear.y * rel[k][axes.z]);
  }
  // Edge k is opposite vertex k: u (k = 0) is c -> b, v is a -> c, w is b -> a.
  int side[3];
  for (int k = 0; k < 3; ++k) {
    int q = (k + 2) % 3, r = (k + 1) % 3;
    double bound = kShearedEdgeBound * (mx[q] * my[r] + my[q] * mx[r]);
    double e = edges[k];
    side[k] = e > bound ? 1 : -e > bound ? -1 : ray_edge_side(ray, p[q], p[r]);
  }
  if (side[0] == 0 || side[0] != side[1] || side[1] != side[2]) return false;  // outside an edge, or degenerate
  // The facing must agree with the sides (it can only disagree on a triangle thinner than its rounding).
  return (det > 0 ? 1 : det < 0 ? -1 : 0) == side[0];
}

// The three edge functions of the sheared triangle, in Real.
template <class Real>
struct Sheared {
  Real ax, ay, bx, by, cx, cy, u, v, w;
};

template <class Real>
Sheared<Real> shear_edges(Real ax, Real ay, Real bx, Real by, Real cx, Real cy) {
  Sheared<Real> s{ax, ay, bx, by, cx, cy, 0, 0, 0};
  s.u = cx * by - cy * bx;  // edge BC: weight of A
  s.v = ax * cy - ay * cx;  // edge CA: weight of B
  s.w = bx * ay - by * ax;  // edge AB: weight of C
  return s;
}
}  // namespace

template <class Real>
std::optional<TriangleHit> ray_triangle_watertight(const Ray& ray, const glm::dvec3& p0d, const glm::dvec3& p1d,
                                                   const glm::dvec3& p2d, double t_min, double t_max, bool tie_rule) {
  V3<Real> d(ray.dir);
  // The axis where the direction is largest becomes z; swap x, y to keep the winding.
  glm::dvec3 ad = glm::abs(ray.dir);
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0) std::swap(kx, ky);
  // Shear so the ray becomes the +z axis through the origin.
  Real sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = Real(1) / d[kz];
  V3<Real> o(ray.origin);
  V3<Real> a = V3<Real>(p0d) - o, b = V3<Real>(p1d) - o, c = V3<Real>(p2d) - o;
  Sheared<Real> e = shear_edges<Real>(a[kx] - sx * a[kz], a[ky] - sy * a[kz], b[kx] - sx * b[kz], b[ky] - sy * b[kz],
                                      c[kx] - sx * c[kz], c[ky] - sy * c[kz]);
  double u = e.u, v = e.v, w = e.w;
  // A zero edge value in float may be rounding: redo that edge function in double (exact there:
  // products of floats are exact in double). Per edge, not all three at once as Woop et al. and pbrt
  // do: recomputing a triangle's non-zero edges too would give a shared edge its exact sign in this
  // triangle but its float sign (which can be wrong) in the neighbour, a possible crack or double hit.
  // Per edge, an edge's value depends only on its two vertices and the ray, the same in both triangles.
  if constexpr (sizeof(Real) < sizeof(double)) {
    if (u == 0 || v == 0 || w == 0) {
      Sheared<double> ed = shear_edges<double>(e.ax, e.ay, e.bx, e.by, e.cx, e.cy);
      if (u == 0) u = ed.u;
      if (v == 0) v = ed.v;
      if (w == 0) w = ed.w;
    }
  }
  double det = u + v + w;
  if constexpr (std::is_same_v<Real, double>) {
    if (tie_rule) {
      // Double with the tie rule: an edge value within its rounding bound of zero takes the exact side.
      if (!edges_decided_exactly(ray, {p0d, p1d, p2d}, {a, b, c}, {{kx, ky, kz}, {sx, sy}}, {u, v, w})) return std::nullopt;
      return finish_watertight({u, v, w}, det, {sz * a[kz], sz * b[kz], sz * c[kz]}, t_min, t_max);
    }
  }
  // Mixed signs: the ray passes outside one edge.
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return std::nullopt;
  if (det == 0) return std::nullopt;  // degenerate in projection, or the ray in the plane
  if (tie_rule && (u == 0 || v == 0 || w == 0)) {
    // The ray passes exactly through an edge (or a vertex: two edges): decide as the nudged ray would.
    // u = det[c, b, dir] / dir_z, v = det[a, c, dir] / dir_z, w = det[b, a, dir] / dir_z.
    double inside = det > 0 ? 1.0 : -1.0;
    glm::dvec3 ad(a), bd(b), cd(c);
    if (u == 0 && !tie_inside(cd, bd, ray, kx, ky, kz, inside)) return std::nullopt;
    if (v == 0 && !tie_inside(ad, cd, ray, kx, ky, kz, inside)) return std::nullopt;
    if (w == 0 && !tie_inside(bd, ad, ray, kx, ky, kz, inside)) return std::nullopt;
  }
  return finish_watertight({u, v, w}, det, {double(sz * a[kz]), double(sz * b[kz]), double(sz * c[kz])}, t_min, t_max);
}

template std::optional<TriangleHit> ray_triangle_planar<float>(const Ray&, const glm::dvec3&, const glm::dvec3&,
                                                               const glm::dvec3&, double, double);
template std::optional<TriangleHit> ray_triangle_planar<double>(const Ray&, const glm::dvec3&, const glm::dvec3&,
                                                                const glm::dvec3&, double, double);
template std::optional<TriangleHit> ray_triangle_moller<float>(const Ray&, const glm::dvec3&, const glm::dvec3&,
                                                               const glm::dvec3&, double, double);
template std::optional<TriangleHit> ray_triangle_moller<double>(const Ray&, const glm::dvec3&, const glm::dvec3&,
                                                                const glm::dvec3&, double, double);
template std::optional<TriangleHit> ray_triangle_watertight<float>(const Ray&, const glm::dvec3&, const glm::dvec3&,
                                                                   const glm::dvec3&, double, double, bool);
template std::optional<TriangleHit> ray_triangle_watertight<double>(const Ray&, const glm::dvec3&, const glm::dvec3&,
                                                                    const glm::dvec3&, double, double, bool);

std::optional<TriangleHit> RayTriangleTest::operator()(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                                       const glm::dvec3& p2, double t_min, double t_max) const {
  bool f = precision == Precision::Float;
  switch (method) {
    case RayTriangleMethod::Planar:
      return f ? ray_triangle_planar<float>(ray, p0, p1, p2, t_min, t_max)
               : ray_triangle_planar<double>(ray, p0, p1, p2, t_min, t_max);
    case RayTriangleMethod::MollerTrumbore:
      return f ? ray_triangle_moller<float>(ray, p0, p1, p2, t_min, t_max)
               : ray_triangle_moller<double>(ray, p0, p1, p2, t_min, t_max);
    case RayTriangleMethod::Watertight:
      break;
  }
  return f ? ray_triangle_watertight<float>(ray, p0, p1, p2, t_min, t_max)
           : ray_triangle_watertight<double>(ray, p0, p1, p2, t_min, t_max);
}

}  // namespace rastray::geometry
