// Point in tetrahedron and tetrahedron-tetrahedron by exact half-spaces (docs/stiff_cases.md, case 9).
#include "common/geometry/tetrahedron.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

// Exact barycentric containment: p = t0 + sum_i l_i (t_i - t0), all l_i >= 0, sum <= 1 (Cramer).
bool point_in_tet_q(const glm::dvec3& p, const Tetrahedron& t) {
  Q m[3][3], r[3];
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 3; ++i) m[k][i] = Q(t[i + 1][k]) - Q(t[0][k]);
    r[k] = Q(p[k]) - Q(t[0][k]);
  }
  auto det = [](Q a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  Q d = det(m), sum = 0;
  for (int i = 0; i < 3; ++i) {
    Q mi[3][3];
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) mi[k][j] = j == i ? r[k] : m[k][j];
    Q l = det(mi) / d;
    if (l < 0) return false;
    sum += l;
  }
  return sum <= 1;
}

// Exact separating axes for non-flat tetrahedra: 4 + 4 face normals and the 36 edge-edge cross
// products (zero ones skipped: parallel edges add no facet to the Minkowski difference).
bool tetrahedra_meet_q(const Tetrahedron& a, const Tetrahedron& b) {
  static constexpr int kE[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  static constexpr int kF[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  auto sub = [](const glm::dvec3& p, const glm::dvec3& q, Q* out) {
    for (int k = 0; k < 3; ++k) out[k] = Q(p[k]) - Q(q[k]);
  };
  auto cross = [](const Q* u, const Q* v, Q* out) {
    out[0] = u[1] * v[2] - u[2] * v[1], out[1] = u[2] * v[0] - u[0] * v[2], out[2] = u[0] * v[1] - u[1] * v[0];
  };
  auto separated = [&](const Q* n) {
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) return false;
    Q amin, amax, bmin, bmax;
    for (int i = 0; i < 4; ++i) {
      Q va = n[0] * Q(a[i].x) + n[1] * Q(a[i].y) + n[2] * Q(a[i].z);
      Q vb = n[0] * Q(b[i].x) + n[1] * Q(b[i].y) + n[2] * Q(b[i].z);
      if (i == 0 || va < amin) amin = va;
      if (i == 0 || va > amax) amax = va;
      if (i == 0 || vb < bmin) bmin = vb;
      if (i == 0 || vb > bmax) bmax = vb;
    }
    return amax < bmin || bmax < amin;
  };
  Q u[3], v[3], n[3];
  for (const Tetrahedron* t : {&a, &b})
    for (const auto& f : kF) {
      sub((*t)[f[1]], (*t)[f[0]], u), sub((*t)[f[2]], (*t)[f[0]], v), cross(u, v, n);
      if (separated(n)) return false;
    }
  for (const auto& ea : kE)
    for (const auto& eb : kE) {
      sub(a[ea[1]], a[ea[0]], u), sub(b[eb[1]], b[eb[0]], v), cross(u, v, n);
      if (separated(n)) return false;
    }
  return true;
}

TEST(GeometryTetrahedron, HandCases) {
  const Tetrahedron t{{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}}};
  EXPECT_TRUE(point_in_tetrahedron({0.5, 0.5, 0.5}, t));
  EXPECT_TRUE(point_in_tetrahedron({1, 1, 0}, t));  // on a face's edge
  EXPECT_TRUE(point_in_tetrahedron({0, 0, 2}, t));  // a vertex
  EXPECT_FALSE(point_in_tetrahedron({1, 1, -1e-300}, t));  // just below the bottom face
  EXPECT_FALSE(point_in_tetrahedron({1, 1, 0.1}, t));
  const Tetrahedron swapped{{{2, 0, 0}, {0, 0, 0}, {0, 2, 0}, {0, 0, 2}}};  // other orientation
  EXPECT_TRUE(point_in_tetrahedron({0.5, 0.5, 0.5}, swapped));
  const Tetrahedron flat{{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}}};  // a square
  EXPECT_TRUE(point_in_tetrahedron({1.5, 1.5, 0}, flat));
  EXPECT_FALSE(point_in_tetrahedron({1.5, 1.5, 1e-300}, flat));
  EXPECT_TRUE(tetrahedra_intersect(
      t, Tetrahedron{{{0.1, 0.1, 0.1}, {0.2, 0.1, 0.1}, {0.1, 0.2, 0.1}, {0.1, 0.1, 0.2}}}));  // inside
  EXPECT_TRUE(tetrahedra_intersect(t, Tetrahedron{{{2, 0, 0}, {3, 0, 0}, {2, 1, 0}, {2, 0, 1}}}));  // sharing a vertex
  EXPECT_TRUE(tetrahedra_intersect(t, Tetrahedron{{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, -2}}}));  // sharing a face
  EXPECT_FALSE(tetrahedra_intersect(t, Tetrahedron{{{3, 3, 3}, {4, 3, 3}, {3, 4, 3}, {3, 3, 4}}}));
  // Edge through edge, no vertex inside the other.
  EXPECT_TRUE(tetrahedra_intersect(t, Tetrahedron{{{0.5, 0.5, -1}, {0.5, 0.5, 3}, {-3, 0.6, 1}, {-3, 0.4, 1}}}));
}

// Random, nearly-touching and small-grid (shared faces, edges, vertices) pairs against exact
// barycentrics and exact separating axes: zero disagreements.
TEST(GeometryTetrahedron, MatchExactRationals) {
  Rng rng(121);
  int disagree = 0, hits = 0, tested = 0;
  for (int i = 0; i < 3000; ++i) {
    Tetrahedron a, b;
    bool grid = i % 2;
    for (auto& p : a) p = grid ? rng.grid3(2) : rng.vec3(-1, 1);
    for (auto& p : b) p = grid ? rng.grid3(2) : rng.vec3(-1, 1);
    if (!grid && i % 4 == 0) b[0] = a[0] + rng.uniform(0, 1) * (a[1] - a[0]);  // a vertex on an edge, rounded
    if (test::orient3d_q(a[0], a[1], a[2], a[3]) == 0 || test::orient3d_q(b[0], b[1], b[2], b[3]) == 0) continue;
    ++tested;
    bool ref = tetrahedra_meet_q(a, b);
    hits += ref;
    disagree += tetrahedra_intersect(a, b) != ref;
    glm::dvec3 p = grid ? rng.grid3(2) : rng.vec3(-1, 1);
    disagree += point_in_tetrahedron(p, a) != point_in_tet_q(p, a);
    disagree += point_in_tetrahedron(b[0], a) != point_in_tet_q(b[0], a);
  }
  EXPECT_GT(tested, 1000);
  EXPECT_GT(hits, tested / 5);
  EXPECT_LT(hits, tested - tested / 10);
  EXPECT_EQ(disagree, 0);
}

}  // namespace
}  // namespace rastray::geometry
