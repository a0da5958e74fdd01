#include "common/geometry/predicates.h"

#include <cmath>

#include "common/geometry/expansion.h"

namespace rastray::geometry {

namespace {
constexpr double kEps = 0x1p-53;  // Shewchuk's epsilon: half an ulp of 1
// First-stage bounds: |computed - exact| <= bound * permanent (Shewchuk 1997, section 4.3).
constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;

thread_local PredicateStats g_stats;

// The exact 2x2 minor p.x q.y - p.y q.x of xy coordinates as an expansion (at most 4 terms).
int minor_xy(double px, double py, double qx, double qy, double* h) {
  double t[4];
  exact::two_product(px, qy, t[1], t[0]);
  exact::two_product(-py, qx, t[3], t[2]);
  double a[2] = {t[0], t[1]};
  double tmp[3];
  int n = exact::grow_expansion(2, a, t[2], tmp);
  return exact::grow_expansion(n, tmp, t[3], h);
}

// The exact xy-orientation det[[x,y,1] of p, q, r] = m(p,q) + m(q,r) + m(r,p) (at most 12 terms).
int orient2d_expansion(double px, double py, double qx, double qy, double rx, double ry, double* h) {
  double m1[4], m2[4], m3[4], s[8];
  int n1 = minor_xy(px, py, qx, qy, m1);
  int n2 = minor_xy(qx, qy, rx, ry, m2);
  int n3 = minor_xy(rx, ry, px, py, m3);
  int ns = exact::expansion_sum(n1, m1, n2, m2, s);
  return exact::expansion_sum(ns, s, n3, m3, h);
}
}  // namespace

PredicateStats& predicate_stats() { return g_stats; }

double orient2d_naive(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
}

double orient3d_naive(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  glm::dvec3 ad = a - d, bd = b - d, cd = c - d;
  return ad.z * (bd.x * cd.y - bd.y * cd.x) + bd.z * (cd.x * ad.y - cd.y * ad.x) + cd.z * (ad.x * bd.y - ad.y * bd.x);
}

int orient2d_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  double h[12];
  int n = orient2d_expansion(a.x, a.y, b.x, b.y, c.x, c.y, h);
  return exact::expansion_sign(n, h);
}

int orient3d_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  // Laplace expansion of det[[x,y,z,1] of a,b,c,d] along z:
  //   z_a O(b,c,d) - z_b O(a,c,d) + z_c O(a,b,d) - z_d O(a,b,c), O the exact xy orientation.
  double o[12], s[24], acc1[48], acc2[96];
  int n = orient2d_expansion(b.x, b.y, c.x, c.y, d.x, d.y, o);
  int ns = exact::scale_expansion(n, o, a.z, s);
  int na = 0;
  for (int i = 0; i < ns; ++i) acc1[i] = s[i];
  na = ns;
  n = orient2d_expansion(a.x, a.y, c.x, c.y, d.x, d.y, o);
  ns = exact::scale_expansion(n, o, -b.z, s);
  int nb = exact::expansion_sum(na, acc1, ns, s, acc2);
  n = orient2d_expansion(a.x, a.y, b.x, b.y, d.x, d.y, o);
  ns = exact::scale_expansion(n, o, c.z, s);
  double acc3[96];
  int nc = exact::expansion_sum(nb, acc2, ns, s, acc3);
  n = orient2d_expansion(a.x, a.y, b.x, b.y, c.x, c.y, o);
  ns = exact::scale_expansion(n, o, -d.z, s);
  int nd = exact::expansion_sum(nc, acc3, ns, s, acc2);
  return exact::expansion_sign(nd, acc2);
}

int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  ++g_stats.orient2d_calls;
  double left = (a.x - c.x) * (b.y - c.y);
  double right = (a.y - c.y) * (b.x - c.x);
  double det = left - right;
  double bound = kOrient2dBound * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  // A zero term makes det the other term alone, computed exactly (the differences' signs are exact).
  if (left == 0 || right == 0) return det > 0 ? 1 : (det < 0 ? -1 : 0);
  ++g_stats.orient2d_exact;
  return orient2d_exact(a, b, c);
}

int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  ++g_stats.orient3d_calls;
  glm::dvec3 ad = a - d, bd = b - d, cd = c - d;
  double bc = bd.x * cd.y, cb = cd.x * bd.y;
  double ca = cd.x * ad.y, ac = ad.x * cd.y;
  double ab = ad.x * bd.y, ba = bd.x * ad.y;
  double det = ad.z * (bc - cb) + bd.z * (ca - ac) + cd.z * (ab - ba);
  double permanent = (std::abs(bc) + std::abs(cb)) * std::abs(ad.z) + (std::abs(ca) + std::abs(ac)) * std::abs(bd.z) +
                     (std::abs(ab) + std::abs(ba)) * std::abs(cd.z);
  double bound = kOrient3dBound * permanent;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  if (permanent == 0) return 0;  // every term exactly zero (e.g. four points in a plane z = const)
  ++g_stats.orient3d_exact;
  return orient3d_exact(a, b, c, d);
}

}  // namespace rastray::geometry
