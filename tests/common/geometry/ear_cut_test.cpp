// Ear cutting of simple (concave) polygons, with collinear and repeated vertices (docs/stiff_cases.md, case 8).
#include "common/geometry/ear_cut.h"

#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

// Twice the signed area of a polygon, exactly.
Q area2_q(std::span<const glm::dvec2> poly) {
  Q s = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    s += Q(a.x) * Q(b.y) - Q(a.y) * Q(b.x);
  }
  return s;
}

// Checks a triangulation: n - 2 triangles, valid indices, each wound like the polygon or flat
// (exact), and the triangles' areas adding up exactly to the polygon's. Returns a failure count.
int check_triangulation(std::span<const glm::dvec2> poly, std::span<const std::array<int, 3>> tris, int count) {
  int bad = 0;
  int n = int(poly.size());
  if (count != n - 2) return 1;
  Q area = area2_q(poly), sum = 0;
  int w = area.sign();
  for (int i = 0; i < count; ++i) {
    for (int k : tris[i]) bad += k < 0 || k >= n;
    if (bad) return bad;
    Q t = test::orient2d_q(poly[tris[i][0]], poly[tris[i][1]], poly[tris[i][2]]);
    bad += t.sign() * w < 0;  // a triangle wound against the polygon would overlap another
    sum += t;
  }
  bad += sum != area;  // with no reversed triangle, the unsigned areas add up too: nothing overlaps
  return bad;
}

// Is the polygon (distinct consecutive vertices) simple? Non-adjacent edges never meet, adjacent ones
// never fold back onto each other. Exact.
bool simple_polygon_q(std::span<const glm::dvec2> p) {
  int n = int(p.size());
  for (int i = 0; i < n; ++i) {
    const glm::dvec2 &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
    if (test::orient2d_q(a, b, c) == 0 && glm::dot(b - a, c - b) <= 0) return false;  // a spike
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the wrap
      if (test::segments_intersect_q(a, b, p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

// Even-odd point in polygon by exact crossing tests (p must not lie on an edge).
bool inside_polygon(const glm::dvec2& p, std::span<const glm::dvec2> poly) {
  bool in = false;
  for (size_t i = 0; i < poly.size(); ++i) {
    glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if ((a.y > p.y) == (b.y > p.y)) continue;  // the edge does not straddle the horizontal through p
    if (a.y > b.y) std::swap(a, b);
    if (orient2d(a, b, p) > 0) in = !in;  // p left of the upward edge: the ray to +x crosses it
  }
  return in;
}

// The triangles tile the polygon: each sample point strictly inside the polygon is strictly inside
// exactly one triangle, and each outside point in none. Samples on a triangle edge are skipped.
int check_tiling(Rng& rng, std::span<const glm::dvec2> poly, std::span<const std::array<int, 3>> tris) {
  glm::dvec2 lo = poly[0], hi = poly[0];
  for (const auto& v : poly) lo = glm::min(lo, v), hi = glm::max(hi, v);
  int bad = 0;
  for (int k = 0; k < 20; ++k) {
    glm::dvec2 p(rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y));
    int count = 0;
    bool on_edge = false;
    for (const auto& t : tris) {
      for (int e = 0; e < 3; ++e) on_edge |= orient2d(poly[t[e]], poly[t[(e + 1) % 3]], p) == 0;
      count += point_strictly_in_triangle_2d(p, poly[t[0]], poly[t[1]], poly[t[2]]);
    }
    if (!on_edge) bad += count != (inside_polygon(p, poly) ? 1 : 0);
  }
  return bad;
}

TEST(GeometryEarCut, HandCases) {
  std::array<int, 16> work;
  std::array<std::array<int, 3>, 16> out;
  const std::array<glm::dvec2, 4> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  int n = ear_cut(square, work, out);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(check_triangulation(square, out, n), 0);
  // An L shape (one reflex vertex), both windings.
  std::array<glm::dvec2, 6> ell{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  n = ear_cut(ell, work, out);
  EXPECT_EQ(check_triangulation(ell, out, n), 0);
  std::reverse(ell.begin(), ell.end());
  EXPECT_EQ(polygon_winding(ell), -1);
  n = ear_cut(ell, work, out);
  EXPECT_EQ(check_triangulation(ell, out, n), 0);
  // Collinear runs and repeated vertices: a square with midpoints and a doubled corner.
  const std::array<glm::dvec2, 9> messy{{{0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};
  n = ear_cut(messy, work, out);
  EXPECT_EQ(n, 7);
  EXPECT_EQ(check_triangulation(messy, out, n), 0);
  // A comb: many reflex vertices, ears only at the teeth.
  const std::array<glm::dvec2, 12> comb{
      {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};
  n = ear_cut(comb, work, out);
  EXPECT_EQ(check_triangulation(comb, out, n), 0);
  // Buffers too small; fewer than three vertices.
  EXPECT_EQ(ear_cut(comb, std::span<int>(work).first(4), out), -1);
  EXPECT_EQ(ear_cut(std::span<const glm::dvec2>(square).first(2), work, out), 0);
  // All collinear: zero area, still n - 2 (flat) triangles.
  const std::array<glm::dvec2, 4> line{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}};
  n = ear_cut(line, work, out);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(check_triangulation(line, out, n), 0);
}

// A keyhole: a square with a square hole, joined by a bridge walked both ways (so two vertices appear
// twice), as OBJ exporters write a face with a hole (Debian's assimp-testmodels, concave_polygon.obj).
// A copy of an ear's corner blocks the ear only if its edges run into it; the ring of triangles tiles.
TEST(GeometryEarCut, KeyholeTouchingItselfAtTheBridge) {
  std::vector<glm::dvec2> keyhole = {{0, 0}, {6, 0}, {6, 6}, {3, 6}, {3, 4}, {4, 4},
                                     {4, 2}, {2, 2}, {2, 4}, {3, 4}, {3, 6}, {0, 6}};
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t start = 0; start < keyhole.size(); ++start) {  // every rotation: each vertex cut first
      std::vector<glm::dvec2> poly(keyhole.begin() + long(start), keyhole.end());
      poly.insert(poly.end(), keyhole.begin(), keyhole.begin() + long(start));
      std::array<int, 16> work;
      std::array<std::array<int, 3>, 16> out;
      int n = ear_cut(poly, work, out);
      EXPECT_EQ(check_triangulation(poly, out, n), 0) << "pass " << pass << " start " << start;
      Rng rng(start);
      EXPECT_EQ(check_tiling(rng, poly, std::span<const std::array<int, 3>>(out.data(), std::max(n, 0))), 0);
    }
    std::reverse(keyhole.begin(), keyhole.end());
  }
}

// Random star-shaped (so simple, usually concave) polygons on an even integer grid, with exact
// collinear midpoints and repeated vertices inserted; simplicity re-checked exactly after rounding.
TEST(GeometryEarCut, RandomConcaveWithCollinearAndRepeated) {
  Rng rng(71);
  int tested = 0, failures = 0;
  for (int it = 0; it < 3000; ++it) {
    std::array<glm::dvec2, 64> poly;
    int n = rng.integer(3, 20);
    double ang[20];
    for (int i = 0; i < n; ++i) ang[i] = rng.uniform(0, 6.283185307179586);
    std::sort(ang, ang + n);
    int m = 0;
    for (int i = 0; i < n; ++i) {
      double r = rng.uniform(2, 50);
      glm::dvec2 p = 2.0 * glm::round(r * glm::dvec2(std::cos(ang[i]), std::sin(ang[i])));
      if (m == 0 || p != poly[m - 1]) poly[m++] = p;
    }
    while (m > 1 && poly[m - 1] == poly[0]) --m;
    if (m < 3) continue;
    if (!simple_polygon_q(std::span<const glm::dvec2>(poly.data(), m))) continue;  // rounding broke it
    // Insert midpoints (exactly collinear: even coordinates) and repeats.
    std::array<glm::dvec2, 64> full;
    int f = 0;
    for (int i = 0; i < m; ++i) {
      full[f++] = poly[i];
      if (rng.integer(0, 4) == 0) full[f++] = poly[i];  // repeated
      if (rng.integer(0, 3) == 0) full[f++] = 0.5 * (poly[i] + poly[(i + 1) % m]);  // collinear
    }
    std::span<const glm::dvec2> s(full.data(), f);
    ++tested;
    std::array<int, 64> work;
    std::array<std::array<int, 3>, 64> out;
    int count = ear_cut(s, work, out);
    std::span<const std::array<int, 3>> tris(out.data(), std::max(count, 0));
    failures += check_triangulation(s, tris, count) != 0;
    failures += check_tiling(rng, s, tris) != 0;
  }
  EXPECT_GT(tested, 1000);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace rastray::geometry
