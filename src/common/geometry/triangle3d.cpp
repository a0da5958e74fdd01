#include "common/geometry/triangle3d.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/geometry/lines2d.h"
#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"

namespace rastray::geometry {

namespace {
// p seen along coordinate axis k: (y, z), (z, x) or (x, y). Exact, and orientation-preserving
// relative to the normal's k component.
glm::dvec2 drop(const glm::dvec3& p, int k) {
  return k == 0 ? glm::dvec2(p.y, p.z) : k == 1 ? glm::dvec2(p.z, p.x) : glm::dvec2(p.x, p.y);
}

// An axis whose projection keeps the triangle non-degenerate (exact), or -1 if it is degenerate.
// The axes are tried largest normal component first so the filter usually decides.
int projection_axis(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  glm::dvec3 n = glm::abs(glm::cross(b - a, c - a));
  int order[3] = {0, 1, 2};
  if (n[order[1]] > n[order[0]]) std::swap(order[0], order[1]);
  if (n[order[2]] > n[order[1]]) std::swap(order[1], order[2]);
  if (n[order[1]] > n[order[0]]) std::swap(order[0], order[1]);
  for (int k : order)
    if (orient2d(drop(a, k), drop(b, k), drop(c, k)) != 0) return k;
  return -1;
}

// Is c on the closed segment ab? (Collinear in every projection, inside the box.)
bool point_on_segment_3d(const glm::dvec3& c, const glm::dvec3& a, const glm::dvec3& b) {
  for (int k = 0; k < 3; ++k)
    if (orient2d(drop(a, k), drop(b, k), drop(c, k)) != 0) return false;
  for (int k = 0; k < 3; ++k)
    if (c[k] < std::min(a[k], b[k]) || c[k] > std::max(a[k], b[k])) return false;
  return true;
}

// Sign pattern helpers for the three vertices' sides of a plane.
bool all_same_strict(const int s[3]) {
  return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0);
}
bool all_zero(const int s[3]) { return s[0] == 0 && s[1] == 0 && s[2] == 0; }
// The vertex alone on its (strict) side with the other two on the opposite closed side, or -1.
int lone_vertex(const int s[3]) {
  for (int i = 0; i < 3; ++i)
    if (s[i] != 0 && s[(i + 1) % 3] * s[i] <= 0 && s[(i + 2) % 3] * s[i] <= 0) return i;
  return -1;
}

bool edges_meet_triangle(const glm::dvec3* e, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return segment_triangle_intersect_3d(e[0], e[1], a, b, c) || segment_triangle_intersect_3d(e[1], e[2], a, b, c) ||
         segment_triangle_intersect_3d(e[2], e[0], a, b, c);
}

// The non-coplanar configuration after Möller's plane tests, rotated as Guigue & Devillers do: p[0]
// alone strictly above plane q (on the side of its normal), p[1], p[2] on or below it, and q[0] alone
// strictly above plane p. Returns false if one triangle meets the other's plane at a single vertex
// only (then `touch` is that vertex's index in a, or 3 + index in b).
struct Canonical {
  glm::dvec3 p[3], q[3];
};
bool canonicalize(const glm::dvec3* a, const glm::dvec3* b, int sa[3], int sb[3], Canonical& out, int& touch) {
  int la = lone_vertex(sa), lb = lone_vertex(sb);
  if (la < 0 || lb < 0) {
    // Two vertices strictly on one side, the third on the plane: that vertex is the only contact.
    const int* s = la < 0 ? sa : sb;
    int i = s[0] == 0 ? 0 : s[1] == 0 ? 1 : 2;
    touch = la < 0 ? i : 3 + i;
    return false;
  }
  for (int i = 0; i < 3; ++i) out.p[i] = a[(la + i) % 3], out.q[i] = b[(lb + i) % 3];  // rotations keep normals
  int pa = sa[la], pb = sb[lb];
  // A lone vertex below the other plane: swapping that plane's triangle's last two vertices flips its
  // normal (the lone vertex stays first, the others stay on their closed side).
  if (pa < 0) std::swap(out.q[1], out.q[2]);
  if (pb < 0) std::swap(out.p[1], out.p[2]);
  return true;
}

// Shared preamble: Möller's two plane rejections, the coplanar case, degenerate triangles (checked
// only when a side triple is all zero, the one place a degenerate triangle shows).
// Returns 0 (disjoint) or 1 (intersect) when decided, -1 to continue with the line-interval stage.
int plane_stage(const glm::dvec3* a, const glm::dvec3* b, int sa[3], int sb[3]) {
  // Side of plane a for each vertex of b (+1 along a's normal), then the other way round.
  for (int i = 0; i < 3; ++i) sb[i] = -orient3d(a[0], a[1], a[2], b[i]);
  if (all_same_strict(sb)) return 0;  // b entirely on one side of plane a
  if (all_zero(sb)) {  // coplanar, or a is degenerate (then every side is zero)
    int ka = projection_axis(a[0], a[1], a[2]);
    if (ka < 0) return edges_meet_triangle(a, b[0], b[1], b[2]) ? 1 : 0;  // a degenerate triangle is its edges
    if (projection_axis(b[0], b[1], b[2]) < 0) return edges_meet_triangle(b, a[0], a[1], a[2]) ? 1 : 0;
    // Coplanar: an exact 2D test in a projection that keeps a non-degenerate.
    return triangles_intersect_2d(drop(a[0], ka), drop(a[1], ka), drop(a[2], ka), drop(b[0], ka), drop(b[1], ka),
                                  drop(b[2], ka))
               ? 1
               : 0;
  }
  for (int i = 0; i < 3; ++i) sa[i] = -orient3d(b[0], b[1], b[2], a[i]);
  if (all_same_strict(sa)) return 0;
  // All zero here means a lies in plane b while b does not lie in plane a: b is degenerate.
  if (all_zero(sa)) return edges_meet_triangle(b, a[0], a[1], a[2]) ? 1 : 0;
  return -1;
}

// Touch at one vertex: is that vertex inside the other (coplanar) triangle?
bool touch_inside(const glm::dvec3* a, const glm::dvec3* b, int touch) {
  if (touch < 3) return point_in_triangle_3d(a[touch], b[0], b[1], b[2]);
  return point_in_triangle_3d(b[touch - 3], a[0], a[1], a[2]);
}
}  // namespace

bool triangle_degenerate_3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return projection_axis(a, b, c) < 0;
}

bool point_in_triangle_3d(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  int k = projection_axis(a, b, c);
  if (k < 0) return point_on_segment_3d(p, a, b) || point_on_segment_3d(p, b, c) || point_on_segment_3d(p, c, a);
  return orient3d(a, b, c, p) == 0 && point_in_triangle_2d(drop(p, k), drop(a, k), drop(b, k), drop(c, k));
}

bool segments_intersect_3d(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r, const glm::dvec3& s) {
  if (orient3d(p, q, r, s) != 0) return false;  // not coplanar
  // A projection that is one-to-one on the common plane: that of any non-collinear triple.
  const glm::dvec3* pts[4] = {&p, &q, &r, &s};
  static constexpr int kTriples[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  int k = -1;
  for (const auto& t : kTriples)
    if ((k = projection_axis(*pts[t[0]], *pts[t[1]], *pts[t[2]])) >= 0) break;
  if (k < 0) {
    // All on one line: drop the axis along which the points spread least (the line is not parallel to it).
    glm::dvec3 lo = glm::min(glm::min(p, q), glm::min(r, s)), hi = glm::max(glm::max(p, q), glm::max(r, s));
    glm::dvec3 ext = hi - lo;
    k = ext.x <= ext.y && ext.x <= ext.z ? 0 : ext.y <= ext.z ? 1 : 2;
  }
  return segments_intersect_2d(drop(p, k), drop(q, k), drop(r, k), drop(s, k));
}

bool segment_triangle_intersect_3d(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b,
                                   const glm::dvec3& c) {
  int k = projection_axis(a, b, c);
  if (k < 0)
    return segments_intersect_3d(p, q, a, b) || segments_intersect_3d(p, q, b, c) || segments_intersect_3d(p, q, c, a);
  int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
  if (sp * sq > 0) return false;  // both ends strictly on one side of the plane
  if (sp == 0 && sq == 0) {  // in the plane: 2D, ends inside or edges crossing
    glm::dvec2 P = drop(p, k), Q = drop(q, k), A = drop(a, k), B = drop(b, k), C = drop(c, k);
    return point_in_triangle_2d(P, A, B, C) || point_in_triangle_2d(Q, A, B, C) || segments_intersect_2d(P, Q, A, B) ||
           segments_intersect_2d(P, Q, B, C) || segments_intersect_2d(P, Q, C, A);
  }
  // The segment meets the plane at one point; it is inside when the line pq passes every edge of the
  // triangle on the same side (the three tetrahedra p q e0 e1 have no two opposite signs).
  int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  bool neg = s1 < 0 || s2 < 0 || s3<0, pos = s1> 0 || s2 > 0 || s3 > 0;
  return !(neg && pos);
}

bool triangles_intersect_3d(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2, const glm::dvec3& b0,
                            const glm::dvec3& b1, const glm::dvec3& b2) {
  const glm::dvec3 a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  int sa[3], sb[3];
  int decided = plane_stage(a, b, sa, sb);
  if (decided >= 0) return decided == 1;
  Canonical c;
  int touch = -1;
  if (!canonicalize(a, b, sa, sb, c, touch)) return touch_inside(a, b, touch);
  // Each triangle cuts the planes' common line L in an interval: [j, i] for p (i on edge p0p1, j on
  // p0p2) and [k, l] for q (k on q0q1, l on q0q2), in the order of p's normal x q's normal.
  // k <= i  <=>  orient3d(p0, p1, q0, q1) >= 0;  j <= l  <=>  orient3d(p0, p2, q0, q2) <= 0.
  return orient3d(c.p[0], c.p[1], c.q[0], c.q[1]) >= 0 && orient3d(c.p[0], c.p[2], c.q[0], c.q[2]) <= 0;
}

bool triangles_intersect_3d_moller(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2,
                                   const glm::dvec3& b0, const glm::dvec3& b1, const glm::dvec3& b2) {
  const glm::dvec3 a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  int sa[3], sb[3];
  int decided = plane_stage(a, b, sa, sb);
  if (decided >= 0) return decided == 1;
  Canonical c;
  int touch = -1;
  if (!canonicalize(a, b, sa, sb, c, touch)) return touch_inside(a, b, touch);
  // Möller: project onto the coordinate axis closest to L's direction; each interval end is where an
  // edge from the lone vertex crosses the other plane, t = P0 + (P1 - P0) d0 / (d0 - d1).
  glm::dvec3 np = glm::cross(c.p[1] - c.p[0], c.p[2] - c.p[0]), nq = glm::cross(c.q[1] - c.q[0], c.q[2] - c.q[0]);
  glm::dvec3 dir = glm::abs(glm::cross(np, nq));
  int axis = dir.x >= dir.y && dir.x >= dir.z ? 0 : dir.y >= dir.z ? 1 : 2;
  auto interval = [axis](const glm::dvec3* t, const glm::dvec3& n, const glm::dvec3& on_plane, double& lo, double& hi) {
    double d0 = glm::dot(n, t[0] - on_plane), d1 = glm::dot(n, t[1] - on_plane), d2 = glm::dot(n, t[2] - on_plane);
    double e1 = d0 != d1 ? t[0][axis] + (t[1][axis] - t[0][axis]) * d0 / (d0 - d1) : t[0][axis];
    double e2 = d0 != d2 ? t[0][axis] + (t[2][axis] - t[0][axis]) * d0 / (d0 - d2) : t[0][axis];
    lo = std::min(e1, e2);
    hi = std::max(e1, e2);
  };
  double plo, phi, qlo, qhi;
  interval(c.p, nq, c.q[0], plo, phi);
  interval(c.q, np, c.p[0], qlo, qhi);
  return plo <= qhi && qlo <= phi;  // the intervals on L overlap
}

bool triangles_intersect_3d_excluding_shared(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2,
                                             const glm::dvec3& b0, const glm::dvec3& b1, const glm::dvec3& b2) {
  const glm::dvec3 a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  int ia[3], ib[3], shared = 0;  // matching vertex indices
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j] && shared < 3) ia[shared] = i, ib[shared] = j, ++shared;
  if (shared == 0) return triangles_intersect_3d(a0, a1, a2, b0, b1, b2);
  int ka = projection_axis(a0, a1, a2), kb = projection_axis(b0, b1, b2);
  if (ka < 0 || kb < 0) return false;  // degenerate: reported as such, not as an intersection
  if (shared >= 3) return true;  // the same triangle twice
  if (shared == 2) {
    // Neighbours across edge vw meet elsewhere only when coplanar with third vertices on one side.
    const glm::dvec3 &v = a[ia[0]], &w = a[ia[1]], &x = a[3 - ia[0] - ia[1]], &y = b[3 - ib[0] - ib[1]];
    if (orient3d(v, w, x, y) != 0) return false;
    return orient2d(drop(v, ka), drop(w, ka), drop(x, ka)) == orient2d(drop(v, ka), drop(w, ka), drop(y, ka));
  }
  // One shared vertex v: T_a and T_b meet elsewhere iff an opposite edge meets the other triangle, or
  // an edge from v runs into the other triangle (in its plane, inside its corner at v).
  const glm::dvec3& v = a[ia[0]];
  const glm::dvec3 &ax = a[(ia[0] + 1) % 3], &ay = a[(ia[0] + 2) % 3];
  const glm::dvec3 &bx = b[(ib[0] + 1) % 3], &by = b[(ib[0] + 2) % 3];
  if (segment_triangle_intersect_3d(ax, ay, b0, b1, b2) || segment_triangle_intersect_3d(bx, by, a0, a1, a2))
    return true;
  // Does the edge from v to x start into the corner (v; e1, e2) of a triangle with projection axis k?
  auto into_corner = [](const glm::dvec3& v, const glm::dvec3& x, const glm::dvec3& e1, const glm::dvec3& e2, int k) {
    if (orient3d(v, e1, e2, x) != 0) return false;  // leaves the plane at v
    glm::dvec2 V = drop(v, k), X = drop(x, k), E1 = drop(e1, k), E2 = drop(e2, k);
    int o = orient2d(V, E1, E2);  // x - v = alpha (e1 - v) + beta (e2 - v) with alpha, beta >= 0
    return orient2d(V, E1, X) * o >= 0 && orient2d(V, X, E2) * o >= 0;
  };
  return into_corner(v, ax, bx, by, kb) || into_corner(v, ay, bx, by, kb) || into_corner(v, bx, ax, ay, ka) ||
         into_corner(v, by, ax, ay, ka);
}

}  // namespace rastray::geometry
