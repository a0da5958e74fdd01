// 3D triangle-triangle (Möller's intervals with exact signs, Guigue-Devillers overlap), segment-
// triangle, point in triangle, and the self-intersection variant (docs/stiff_cases.md, case 19). Their cost
// per pair is bench/triangle3d_bench.cpp.
#include "common/geometry/triangle3d.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

// ---- Exact reference: the intersection set itself, in rationals. ----
struct Q3 {
  Q x, y, z;
};
Q3 q3(const glm::dvec3& p) { return {Q(p.x), Q(p.y), Q(p.z)}; }
Q3 operator-(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Q3 operator+(const Q3& a, const Q3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Q3 operator*(const Q& s, const Q3& a) { return {s * a.x, s * a.y, s * a.z}; }
Q dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Q3 cross(const Q3& a, const Q3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
bool is_zero(const Q3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }
bool equal(const Q3& a, const Q3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// The vertices (possibly repeated) of a ∩ b for a non-degenerate b: slice a with b's plane (or take
// a whole if coplanar), then clip by b's three edge half-planes (Sutherland-Hodgman). Returns count.
int intersection_q(const Q3 a[3], const Q3 b[3], Q3* out) {
  Q3 n = cross(b[1] - b[0], b[2] - b[0]);
  Q sd[3];
  for (int i = 0; i < 3; ++i) sd[i] = dot(n, a[i] - b[0]);
  Q3 buf[2][16];
  int m = 0;
  if (sd[0] == 0 && sd[1] == 0 && sd[2] == 0) {
    for (int i = 0; i < 3; ++i) buf[0][m++] = a[i];
  } else {
    for (int i = 0; i < 3; ++i) {
      int j = (i + 1) % 3;
      if (sd[i] == 0) buf[0][m++] = a[i];
      if ((sd[i] > 0 && sd[j] < 0) || (sd[i] < 0 && sd[j] > 0))
        buf[0][m++] = a[i] + (sd[i] / (sd[i] - sd[j])) * (a[j] - a[i]);
    }
  }
  int cur = 0;
  for (int e = 0; e < 3 && m > 0; ++e) {
    Q3 in = cross(n, b[(e + 1) % 3] - b[e]);  // points into b (b is counterclockwise about n)
    int k = 0;
    for (int i = 0; i < m; ++i) {
      const Q3 &p = buf[cur][i], &q = buf[cur][(i + 1) % m];
      Q vp = dot(in, p - b[e]), vq = dot(in, q - b[e]);
      if (vp >= 0) buf[1 - cur][k++] = p;
      if ((vp > 0 && vq < 0) || (vp < 0 && vq > 0)) buf[1 - cur][k++] = p + (vp / (vp - vq)) * (q - p);
    }
    cur = 1 - cur;
    m = k;
  }
  for (int i = 0; i < m; ++i) out[i] = buf[cur][i];
  return m;
}

bool degenerate_q(const Q3 t[3]) { return is_zero(cross(t[1] - t[0], t[2] - t[0])); }

// Closed segments in 3D, exactly (for degenerate triangles).
bool segments_meet_q(const Q3& p, const Q3& q, const Q3& r, const Q3& s) {
  Q3 u = q - p, w = s - r, v = r - p, uw = cross(u, w);
  if (!is_zero(uw)) {
    if (dot(v, uw) != 0) return false;  // skew
    Q den = dot(uw, uw), t = dot(cross(v, w), uw) / den, k = dot(cross(v, u), uw) / den;
    return t >= 0 && t <= 1 && k >= 0 && k <= 1;
  }
  auto on_seg = [](const Q3& x, const Q3& a, const Q3& b) {  // x on segment ab (ab may be a point)
    Q3 d = b - a;
    if (is_zero(d)) return equal(x, a);
    Q t = dot(x - a, d);
    return is_zero(cross(x - a, d)) && t >= 0 && t <= dot(d, d);
  };
  return on_seg(p, r, s) || on_seg(q, r, s) || on_seg(r, p, q) || on_seg(s, p, q);
}

// Do two closed triangles meet? Exact; degenerate ones as the union of their edges.
bool triangles_meet_q(const Q3 a[3], const Q3 b[3]) {
  Q3 out[16];
  if (!degenerate_q(b)) return intersection_q(a, b, out) > 0;
  if (!degenerate_q(a)) return intersection_q(b, a, out) > 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segments_meet_q(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3])) return true;
  return false;
}

// Do non-degenerate triangles meet outside the convex hull of their shared (equal) vertices?
bool meet_beyond_shared_q(const glm::dvec3 a[3], const glm::dvec3 b[3]) {
  Q3 qa[3] = {q3(a[0]), q3(a[1]), q3(a[2])}, qb[3] = {q3(b[0]), q3(b[1]), q3(b[2])};
  Q3 shared[3];
  int ns = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) shared[ns++] = qa[i];
  if (ns >= 3) return true;  // the same triangle twice counts
  Q3 out[16];
  int m = intersection_q(qa, qb, out);
  for (int i = 0; i < m; ++i) {
    bool in_shared = false;
    if (ns == 1) in_shared = equal(out[i], shared[0]);
    if (ns == 2) {
      Q3 d = shared[1] - shared[0], x = out[i] - shared[0];
      in_shared = is_zero(cross(x, d)) && dot(x, d) >= 0 && dot(x, d) <= dot(d, d);
    }
    if (!in_shared) return true;
  }
  return false;
}

// ---- Hand cases. ----
TEST(GeometryTriangle3d, HandCases) {
  const glm::dvec3 a0(0, 0, 0), a1(4, 0, 0), a2(0, 4, 0);
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {1, 1, -1}, {1, 1, 1}, {2, 1, 0}));  // piercing
  EXPECT_FALSE(triangles_intersect_3d(a0, a1, a2, {1, 1, 1}, {1, 1, 2}, {2, 1, 1}));  // above
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {1, 1, 0}, {1, 1, 2}, {2, 1, 2}));  // a vertex touches
  EXPECT_FALSE(triangles_intersect_3d(a0, a1, a2, {3, 3, 0}, {3, 3, 2}, {4, 3, 2}));  // touches the plane outside
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {2, 2, 0}, {2, 2, 2}, {3, 3, 2}));  // touches the hypotenuse
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}));  // coplanar, inside
  EXPECT_FALSE(triangles_intersect_3d(a0, a1, a2, {3, 3, 0}, {5, 3, 0}, {3, 5, 0}));  // coplanar, apart
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {4, 0, 0}, {0, 4, 0}, {4, 4, 0}));  // coplanar, shared edge
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {-1, 1, -1}, {5, 1, -1}, {2, 1, 3}));  // crossing through both edges
  EXPECT_TRUE(triangles_intersect_3d(a0, a1, a2, {1, 1, 0}, {1, 1, 0}, {1, 1, 5}));  // degenerate, touching
  EXPECT_FALSE(triangles_intersect_3d(a0, a1, a2, {1, 1, 1e-300}, {1, 1, 1}, {1, 1, 5}));  // degenerate, just above
  // Nearly coplanar: Möller's absolute 1e-6 snap would call these touching; exact signs do not.
  EXPECT_FALSE(triangles_intersect_3d(a0, a1, a2, {1, 1, 1e-9}, {2, 1, 1e-9}, {1, 2, 2e-9}));
  EXPECT_TRUE(point_in_triangle_3d({1, 1, 0}, a0, a1, a2));
  EXPECT_FALSE(point_in_triangle_3d({1, 1, 1e-300}, a0, a1, a2));
  EXPECT_TRUE(segment_triangle_intersect_3d({1, 1, -1}, {1, 1, 1}, a0, a1, a2));
  EXPECT_TRUE(segment_triangle_intersect_3d({1, 1, 0}, {1, 1, 1}, a0, a1, a2));  // end on the face
  EXPECT_FALSE(segment_triangle_intersect_3d({1, 1, 0.5}, {1, 1, 1}, a0, a1, a2));
  EXPECT_TRUE(segment_triangle_intersect_3d({-1, 1, 0}, {5, 1, 0}, a0, a1, a2));  // in the plane, across
  EXPECT_TRUE(segments_intersect_3d({0, 0, 0}, {2, 2, 2}, {0, 2, 0}, {2, 0, 2}));
  EXPECT_FALSE(segments_intersect_3d({0, 0, 0}, {2, 2, 2}, {0, 2, 0}, {2, 0, 2.5}));
  EXPECT_TRUE(segments_intersect_3d({0, 0, 0}, {2, 2, 2}, {1, 1, 1}, {3, 3, 3}));  // collinear overlap
  EXPECT_TRUE(triangle_degenerate_3d({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  EXPECT_FALSE(triangle_degenerate_3d({0, 0, 0}, {1, 1, 1}, {3, 3, 3.0000000000000004}));
}

TEST(GeometryTriangle3d, ExcludingSharedHandCases) {
  const glm::dvec3 v(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  // Neighbours across edge v-x.
  EXPECT_FALSE(triangles_intersect_3d_excluding_shared(v, x, y, x, v, {0.5, -1, 0.3}));  // a fold
  EXPECT_FALSE(triangles_intersect_3d_excluding_shared(v, x, y, x, v, {0.5, -1, 0}));  // flat, opposite sides
  EXPECT_TRUE(triangles_intersect_3d_excluding_shared(v, x, y, x, v, {0.5, 0.2, 0}));  // folded back onto it
  EXPECT_TRUE(triangles_intersect_3d(v, x, y, x, v, {0.5, -1, 0.3}));  // the plain test: they touch
  // Sharing vertex v only.
  EXPECT_FALSE(triangles_intersect_3d_excluding_shared(v, x, y, v, {-1, 0, 0}, {0, -1, 0.5}));  // fan neighbours
  EXPECT_TRUE(triangles_intersect_3d_excluding_shared(v, x, y, v, {0.2, 0.2, -1}, {0.2, 0.3, 1}));  // cuts through
  EXPECT_TRUE(
      triangles_intersect_3d_excluding_shared(v, x, y, v, {0.5, 0.5, 0}, {0.2, 0.6, 1}));  // an edge in the face
  EXPECT_FALSE(
      triangles_intersect_3d_excluding_shared(v, x, y, v, {-0.5, -0.5, 0}, {-0.2, -0.6, 1}));  // edge points away
  EXPECT_TRUE(triangles_intersect_3d_excluding_shared(v, x, y, y, v, x));  // a duplicate face
  EXPECT_FALSE(triangles_intersect_3d_excluding_shared(v, x, {2, 0, 0}, v, {0, 0, 1}, {0, 1, 1}));  // degenerate
  EXPECT_FALSE(
      triangles_intersect_3d_excluding_shared(v, x, y, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}));  // none shared, apart
}

// Random (doubles), small-integer-grid (coplanar, touching, shared, degenerate) and nearly-touching
// triangle pairs against the exact intersection set: zero disagreements for the exact test. Möller's
// double-precision intervals are counted, not asserted.
TEST(GeometryTriangle3d, MatchExactIntersectionSet) {
  Rng rng(111);
  int disagree = 0, moller_disagree = 0, hits = 0, seg_disagree = 0, n = 0;
  for (int i = 0; i < 12000; ++i, ++n) {
    glm::dvec3 t[6];
    int kind = i % 4;
    for (auto& p : t) p = kind == 0 ? rng.vec3(-1, 1) : kind == 1 ? rng.grid3(2) : rng.grid3(4);
    if (kind == 2)
      for (int k = 3; k < 6; ++k) t[k].z = t[0].z;  // many coplanar pairs
    if (kind == 3) {  // b's vertex on a (up to rounding), the others either side
      glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
      double u = rng.uniform(0, 1), w = rng.uniform(0, 1 - u);
      t[3] = t[0] + u * e1 + w * e2;
      glm::dvec3 nrm = glm::cross(e1, e2);
      t[4] = t[3] + nrm + rng.vec3(-1, 1);
      t[5] = t[3] + (rng.integer(0, 1) ? 1.0 : -1.0) * nrm + rng.vec3(-1, 1);
    }
    Q3 qa[3] = {q3(t[0]), q3(t[1]), q3(t[2])}, qb[3] = {q3(t[3]), q3(t[4]), q3(t[5])};
    bool ref = triangles_meet_q(qa, qb);
    hits += ref;
    disagree += triangles_intersect_3d(t[0], t[1], t[2], t[3], t[4], t[5]) != ref;
    disagree += triangles_intersect_3d(t[3], t[4], t[5], t[0], t[1], t[2]) != ref;  // symmetric
    moller_disagree += triangles_intersect_3d_moller(t[0], t[1], t[2], t[3], t[4], t[5]) != ref;
    // Segment-triangle: b's first edge as a degenerate triangle (the reference's segment case).
    Q3 seg[3] = {qb[0], qb[1], qb[1]};
    seg_disagree += segment_triangle_intersect_3d(t[3], t[4], t[0], t[1], t[2]) != triangles_meet_q(qa, seg);
  }
  std::printf(
      "  tri-tri 3D (%d pairs, %d meet): exact wrong %d; Moller with double intervals wrong %d; "
      "segment-triangle wrong %d\n",
      n, hits, disagree, moller_disagree, seg_disagree);
  EXPECT_GT(hits, n / 5);
  EXPECT_LT(hits, n - n / 5);
  EXPECT_EQ(disagree, 0);
  EXPECT_EQ(seg_disagree, 0);
}

// Pairs sharing one or two vertices (small grid: coplanar folds, fans, piercings): the
// self-intersection variant against the exact intersection set minus the shared vertices/edge.
TEST(GeometryTriangle3d, ExcludingSharedMatchesExact) {
  Rng rng(112);
  int disagree = 0, tested = 0, beyond = 0;
  for (int i = 0; i < 20000; ++i) {
    glm::dvec3 a[3], b[3];
    for (auto& p : a) p = rng.grid3(2);
    for (auto& p : b) p = rng.grid3(2);
    int share = 1 + i % 2;
    int ia = rng.integer(0, 2), ib = rng.integer(0, 2);
    b[ib] = a[ia];
    if (share == 2) b[(ib + 1) % 3] = a[(ia + 1 + rng.integer(0, 1)) % 3];
    if (triangle_degenerate_3d(a[0], a[1], a[2]) || triangle_degenerate_3d(b[0], b[1], b[2])) continue;
    ++tested;
    bool ref = meet_beyond_shared_q(a, b);
    beyond += ref;
    disagree += triangles_intersect_3d_excluding_shared(a[0], a[1], a[2], b[0], b[1], b[2]) != ref;
  }
  std::printf("  excluding shared: %d non-degenerate pairs, %d meet beyond what they share\n", tested, beyond);
  EXPECT_GT(tested, 5000);
  EXPECT_GT(beyond, tested / 20);
  EXPECT_EQ(disagree, 0);
}

// A closed UV sphere has no self-intersection; pulling one vertex through to the far side makes
// its fan pierce the surface there. All pairs tested (what a mesh check does after its BVH).
TEST(GeometryTriangle3d, MeshSelfIntersections) {
  constexpr int kStacks = 8, kSlices = 12, kTris = 2 * kSlices * (kStacks - 1);
  static glm::dvec3 pos[kSlices * (kStacks - 1) + 2];
  static std::array<int, 3> tri[kTris];
  auto vid = [](int stack, int slice) {  // stack 0 and kStacks are the poles
    if (stack == 0) return 0;
    if (stack == kStacks) return 1;
    return 2 + (stack - 1) * kSlices + (slice % kSlices);
  };
  for (int s = 0; s <= kStacks; ++s)
    for (int k = 0; k < kSlices; ++k) {
      double th = M_PI * s / kStacks, ph = 2 * M_PI * k / kSlices;
      pos[vid(s, k)] = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    }
  int nt = 0;
  for (int s = 0; s < kStacks; ++s)
    for (int k = 0; k < kSlices; ++k) {
      int a = vid(s, k), b = vid(s + 1, k), c = vid(s + 1, k + 1), d = vid(s, k + 1);
      if (s > 0) tri[nt++] = {a, b, d};
      if (s < kStacks - 1) tri[nt++] = {b, c, d};
    }
  ASSERT_EQ(nt, kTris);
  auto count_pairs = [&](int* touching_moved, int moved) {
    int pairs = 0;
    for (int i = 0; i < nt; ++i)
      for (int j = i + 1; j < nt; ++j) {
        const auto &p = tri[i], &q = tri[j];
        if (triangles_intersect_3d_excluding_shared(pos[p[0]], pos[p[1]], pos[p[2]], pos[q[0]], pos[q[1]], pos[q[2]])) {
          ++pairs;
          bool has = false;
          for (int k = 0; k < 3; ++k) has |= p[k] == moved || q[k] == moved;
          *touching_moved += has;
        }
      }
    return pairs;
  };
  int with_moved = 0;
  EXPECT_EQ(count_pairs(&with_moved, -1), 0);  // the closed sphere is clean
  const int moved = vid(kStacks / 2, 3);
  pos[moved] = -1.5 * pos[moved];  // through the centre and out of the far side
  with_moved = 0;
  int pairs = count_pairs(&with_moved, moved);
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(with_moved, pairs);  // every reported pair involves the moved vertex's fan
  std::printf("  UV sphere (%d triangles): 0 self-intersecting pairs; with one vertex pulled through, %d\n", nt, pairs);
}

}  // namespace
}  // namespace rastray::geometry
