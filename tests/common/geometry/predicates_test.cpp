// orient2d / orient3d: exact signs against exact rationals, and the near-collinear grid of Kettner et al.,
// "Classroom examples of robustness problems" (2008); docs/stiff_cases.md, case 6. Their cost per call is
// bench/predicates_bench.cpp.
#include "common/geometry/predicates.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::orient2d_q;
using test::orient3d_q;
using test::Rng;
using test::sign_of;

int sign_of_double(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

TEST(GeometryPredicates, Orient2dHandCases) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);  // counterclockwise
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);  // clockwise
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {3, 3}), 0);  // collinear
  EXPECT_EQ(orient2d({0, 0}, {0, 0}, {3, 3}), 0);  // repeated point
  EXPECT_EQ(orient2d({1e150, 1e150}, {-1e150, 1e150}, {0, -1e150}), 1);  // huge, products still finite
  EXPECT_EQ(orient2d({1e-150, 1e-150}, {-1e-150, 1e-150}, {0, -1e-150}), 1);  // tiny, products still normal
  // Collinear in exact arithmetic although the double differences round: 0.1 is not 1/10.
  EXPECT_EQ(orient2d({0.1, 0.1}, {0.3, 0.3}, {0.7, 0.7}), sign_of(orient2d_q({0.1, 0.1}, {0.3, 0.3}, {0.7, 0.7})));
}

TEST(GeometryPredicates, Orient3dHandCases) {
  glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(orient3d(a, b, c, {0, 0, -1}), 1);  // below abc (abc ccw seen from above): positive
  EXPECT_EQ(orient3d(a, b, c, {0, 0, 1}), -1);
  EXPECT_EQ(orient3d(a, b, c, {5, 7, 0}), 0);  // in the plane
  EXPECT_EQ(orient3d(a, a, c, {5, 7, 3}), 0);  // degenerate face
  EXPECT_EQ(orient3d(b, a, c, {0, 0, -1}), -1);  // swapping two vertices flips the sign
}

// Random points, and points nearly on a line / plane (a few ulps off): exact agrees with GMP always.
TEST(GeometryPredicates, RandomAndNearDegenerateMatchExact) {
  Rng rng(1);
  int disagree2 = 0, disagree3 = 0, naive_wrong2 = 0, naive_wrong3 = 0, n = 0;
  for (int i = 0; i < 20000; ++i, ++n) {
    glm::dvec2 a = rng.vec2(-10, 10), b = rng.vec2(-10, 10), c;
    if (i % 2) {
      c = rng.vec2(-10, 10);
    } else {  // on the line ab up to rounding, then nudged by up to 3 ulps
      double t = rng.uniform(-2, 3);
      c = a + t * (b - a);
      for (int k = rng.integer(0, 3); k > 0; --k) c.x = std::nextafter(c.x, rng.integer(0, 1) ? 1e9 : -1e9);
    }
    int ref = sign_of(orient2d_q(a, b, c));
    disagree2 += orient2d(a, b, c) != ref;
    naive_wrong2 += sign_of_double(orient2d_naive(a, b, c)) != ref;
    disagree2 += orient2d_exact(a, b, c) != ref;

    glm::dvec3 p = rng.vec3(-10, 10), q = rng.vec3(-10, 10), r = rng.vec3(-10, 10), s;
    if (i % 2) {
      s = rng.vec3(-10, 10);
    } else {  // in the plane pqr up to rounding, nudged
      double u = rng.uniform(-1, 2), v = rng.uniform(-1, 2);
      s = p + u * (q - p) + v * (r - p);
      for (int k = rng.integer(0, 3); k > 0; --k) s.z = std::nextafter(s.z, rng.integer(0, 1) ? 1e9 : -1e9);
    }
    int ref3 = sign_of(orient3d_q(p, q, r, s));
    disagree3 += orient3d(p, q, r, s) != ref3;
    disagree3 += orient3d_exact(p, q, r, s) != ref3;
    naive_wrong3 += sign_of_double(orient3d_naive(p, q, r, s)) != ref3;
  }
  std::printf("  random + near-degenerate (%d each): plain double wrong sign: orient2d %d, orient3d %d\n", n,
              naive_wrong2, naive_wrong3);
  EXPECT_EQ(disagree2, 0);
  EXPECT_EQ(disagree3, 0);
}

// Integer grids: many exact zeros (collinear and coplanar), which the filter must hand to exact.
TEST(GeometryPredicates, IntegerGridZerosAreExact) {
  Rng rng(2);
  int disagree = 0, zeros = 0;
  for (int i = 0; i < 20000; ++i) {
    glm::dvec3 a = rng.grid3(3), b = rng.grid3(3), c = rng.grid3(3), d = rng.grid3(3);
    int ref = sign_of(orient3d_q(a, b, c, d));
    zeros += ref == 0;
    disagree += orient3d(a, b, c, d) != ref;
    glm::dvec2 p = rng.grid2(3), q = rng.grid2(3), r = rng.grid2(3);
    disagree += orient2d(p, q, r) != sign_of(orient2d_q(p, q, r));
  }
  EXPECT_GT(zeros, 1000);  // the grid does produce degenerate cases
  EXPECT_EQ(disagree, 0);
}

// The classic near-collinear grid: p = (0.5 + x u, 0.5 + y u), u = 2^-53, against q = (12, 12),
// r = (24, 24), 256 x 256 cells. Exact must match GMP in every cell; plain double is wrong in ~18%.
TEST(GeometryPredicates, NearCollinearGridMatchesGmp) {
  const double u = 0x1p-53;
  const glm::dvec2 q(12, 12), r(24, 24);
  int wrong_exact = 0, wrong_naive = 0, cells = 0;
  PredicateStats before = predicate_stats();
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x, ++cells) {
      glm::dvec2 p(0.5 + x * u, 0.5 + y * u);
      int ref = sign_of(orient2d_q(p, q, r));
      wrong_exact += orient2d(p, q, r) != ref;
      wrong_naive += sign_of_double(orient2d_naive(p, q, r)) != ref;
    }
  long long fallbacks = predicate_stats().orient2d_exact - before.orient2d_exact;
  std::printf(
      "  near-collinear grid (%s reference): exact wrong %d of %d; plain double wrong %d (%.1f%%); "
      "filter fell back to exact in %.1f%% of cells\n",
      test::kExactName, wrong_exact, cells, wrong_naive, 100.0 * wrong_naive / cells, 100.0 * fallbacks / cells);
  EXPECT_EQ(wrong_exact, 0);
  // The grid is the textbook failure: if plain double were right here the test would show nothing.
  EXPECT_GT(wrong_naive, cells / 20);
}

}  // namespace
}  // namespace rastray::geometry
