// ray_exact: the side of an edge a ray passes and which of two planes it meets first, against exact
// rationals on inputs built to be ties or within a few ulps of one (where a double evaluation guesses).
#include "common/geometry/ray_exact.h"

#include <gtest/gtest.h>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

int sign_q(const Q& x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

struct Q3 {
  Q x, y, z;
};
Q3 q3(const glm::dvec3& v) { return {Q(v.x), Q(v.y), Q(v.z)}; }
Q3 sub(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Q det_q(const Q3& p, const Q3& q, const Q3& r) {
  return p.x * (q.y * r.z - q.z * r.y) + p.y * (q.z * r.x - q.x * r.z) + p.z * (q.x * r.y - q.y * r.x);
}
Q edge_q(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b) {
  Q3 oq = q3(o);
  return det_q(sub(q3(a), oq), sub(q3(b), oq), q3(d));
}
// t where the ray meets the triangle's plane, as a rational.
Q plane_t_q(const Ray& ray, const TrianglePoints& t) {
  Q3 o = q3(ray.origin), a = q3(t[0]), b = q3(t[1]), c = q3(t[2]);
  return det_q(sub(a, o), sub(b, o), sub(c, o)) / det_q(sub(b, a), sub(c, a), q3(ray.dir));
}

// A point on segment ab nudged by k ulps: exactly on the line for k = 0 only when the rounding allows.
glm::dvec3 near_line(const glm::dvec3& a, const glm::dvec3& b, double s, int k) {
  glm::dvec3 p = a + s * (b - a);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < std::abs(k); ++j) p[i] = std::nextafter(p[i], k > 0 ? INFINITY : -INFINITY);
  return p;
}

TEST(RayExact, EdgeOrientationMatchesRationalsNearTies) {
  Rng rng(15);
  int double_wrong = 0;  // how often the plain double determinant has the wrong sign: the inputs are hard
  for (int n = 0; n < 20000; ++n) {
    double offset = n % 4 == 0 ? 0.0 : std::pow(10.0, rng.integer(0, 7));
    glm::dvec3 o = rng.vec3(-1, 1) + offset, a = rng.vec3(-1, 1) + offset, b = rng.vec3(-1, 1) + offset;
    // The ray aimed at a point within a few ulps of the edge's line.
    glm::dvec3 target = near_line(a, b, rng.uniform(-0.5, 1.5), rng.integer(-3, 3));
    glm::dvec3 d = target - o;
    int want = sign_q(edge_q(o, d, a, b));
    double naive = glm::dot(a - o, glm::cross(b - o, d));
    double_wrong += (naive > 0) - (naive < 0) != want;
    ASSERT_EQ(ray_edge_orientation(o, d, a, b), want) << n;
  }
  // Exact zeros on a grid (integers are exact), decided by the nudge when tied.
  for (int n = 0; n < 2000; ++n) {
    glm::dvec3 o = rng.grid3(8), a = rng.grid3(8), b = rng.grid3(8);
    glm::dvec3 d = a + double(rng.integer(0, 3)) * (b - a) - o;  // through the line: an exact tie
    if (d == glm::dvec3(0)) continue;
    ASSERT_EQ(ray_edge_orientation(o, d, a, b), 0);
    Ray ray{o, d, rng.unit3(), rng.unit3()};
    int want = sign_q(edge_q(o, ray.tie_first, a, b));
    if (want == 0) want = sign_q(edge_q(o, ray.tie_second, a, b));
    ASSERT_EQ(ray_edge_side(ray, a, b), want);
  }
  EXPECT_GT(double_wrong, 100) << "the near-line inputs should defeat a plain double evaluation";
}

TEST(RayExact, CrossesTriangleAgreesWithTheEdgeSigns) {
  Ray ray{{0, 0, 5}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}};
  EXPECT_TRUE(ray_crosses_triangle(ray, {{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}}));
  EXPECT_TRUE(ray_crosses_triangle(ray, {{{-1, -1, 0}, {0, 1, 0}, {1, -1, 0}}}));  // either winding
  EXPECT_FALSE(ray_crosses_triangle(ray, {{{1, 1, 0}, {2, 1, 0}, {1, 2, 0}}}));
  // Two triangles sharing the edge x = 0 through the ray: exactly one of them has it.
  TrianglePoints left{{{0, -1, 0}, {0, 1, 0}, {-1, 0, 0}}}, right{{{0, 1, 0}, {0, -1, 0}, {1, 0, 0}}};
  EXPECT_NE(ray_crosses_triangle(ray, left), ray_crosses_triangle(ray, right));
  EXPECT_FALSE(ray_crosses_triangle(ray, {{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}}));  // degenerate: never
}

TEST(RayExact, ComparePlaneHitsMatchesRationals) {
  Rng rng(16);
  int double_wrong = 0;  // how often comparing the double plane distances gets the order wrong
  for (int n = 0; n < 5000; ++n) {
    double offset = n % 3 == 0 ? 0.0 : std::pow(10.0, rng.integer(0, 7));
    Ray ray{rng.vec3(-1, 1) + offset, rng.vec3(-1, 1), {1, 0, 0}, {0, 1, 0}};
    TrianglePoints t1{rng.vec3(-1, 1) + offset, rng.vec3(-1, 1) + offset, rng.vec3(-1, 1) + offset};
    TrianglePoints t2 = t1;
    // The second triangle: the first's plane through other points (a coplanar overlap) or nudged by an ulp.
    for (glm::dvec3& p : t2) p = near_line(t1[0], p, rng.uniform(0.2, 1.0), n % 2 ? 0 : rng.integer(-1, 1));
    Q d1 = det_q(sub(q3(t1[1]), q3(t1[0])), sub(q3(t1[2]), q3(t1[0])), q3(ray.dir));
    Q d2 = det_q(sub(q3(t2[1]), q3(t2[0])), sub(q3(t2[2]), q3(t2[0])), q3(ray.dir));
    if (d1 == 0 || d2 == 0) continue;
    int want = sign_q(plane_t_q(ray, t1) - plane_t_q(ray, t2));
    auto plane_t = [&](const TrianglePoints& t) {
      glm::dvec3 nrm = glm::cross(t[1] - t[0], t[2] - t[0]);
      return glm::dot(nrm, t[0] - ray.origin) / glm::dot(nrm, ray.dir);
    };
    double diff = plane_t(t1) - plane_t(t2);
    double_wrong += (diff > 0) - (diff < 0) != want;
    ASSERT_EQ(compare_plane_hits(ray, t1, t2), want) << n;
  }
  // Exactly the same plane through different integer points: equal, whatever the ray.
  Ray ray{{0.1, 0.2, 7}, {0.01, -0.03, -1}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(compare_plane_hits(ray, {{{0, 0, 1}, {4, 0, 1}, {0, 4, 1}}}, {{{1, 1, 1}, {-3, 1, 1}, {1, -5, 1}}}), 0);
  EXPECT_EQ(compare_plane_hits(ray, {{{0, 0, 1}, {4, 0, 1}, {0, 4, 1}}}, {{{0, 0, 2}, {4, 0, 2}, {0, 4, 2}}}), 1);
  EXPECT_GT(double_wrong, 100) << "the coplanar and 1-ulp inputs should defeat a plain double comparison";
}

TEST(RayExact, DepthsTooCloseIsRelative) {
  EXPECT_TRUE(depths_too_close(1.0, 1.0 + 1e-12));
  EXPECT_FALSE(depths_too_close(1.0, 1.0 + 1e-6));
  EXPECT_TRUE(depths_too_close(1e7, 1e7 + 1e-4));
  EXPECT_FALSE(depths_too_close(1e-7, 2e-7));
}

}  // namespace
}  // namespace rastray::geometry
