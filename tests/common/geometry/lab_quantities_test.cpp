// The geometry functions the viewer's intersection lab shows step by step: the planar frame, the textbook
// ray-sphere quadratic and ulp distances, the torus quartic, Möller's line intervals and the slabs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/geometry/boxes.h"
#include "common/geometry/plane.h"
#include "common/geometry/plane_frame.h"
#include "common/geometry/polynomial.h"
#include "common/geometry/ray_sphere.h"
#include "common/geometry/ray_sphere_textbook.h"
#include "common/geometry/slabs.h"
#include "common/geometry/torus_quartic.h"
#include "common/geometry/tri_tri_line.h"
#include "common/geometry/triangle3d.h"

namespace rastray::geometry {
namespace {

TEST(GeometryLabQuantities, PlaneFrameIsOrthonormalAndGivesLinePlanesT) {
  PlaneFrame f = plane_frame({1, 2, 3}, {0, 0, 2});
  EXPECT_EQ(f.n, glm::dvec3(0, 0, 1));
  EXPECT_EQ(glm::cross(f.u, f.w), f.n);  // right-handed
  EXPECT_EQ(frame_point(f, {1, 2, 8}), glm::dvec3(0, 0, 5));
  FrameRay r = ray_in_plane_frame(f, {1, 2, 8}, {0, 0, -2});
  EXPECT_EQ(r.t, 2.5);  // -5 / -2
  PlaneFrame g = plane_frame({0.3, -1, 2}, {1, 2, -0.5});
  for (const glm::dvec3& v : {g.u, g.w, g.n}) EXPECT_NEAR(glm::length(v), 1, 1e-15);
  EXPECT_NEAR(glm::dot(g.u, g.w), 0, 1e-15);
  glm::dvec3 s(2, 3, 4), l(-0.4, -1, 0.7);
  auto hit = line_plane(s, l, Plane{g.n, glm::dot(g.n, g.origin)});
  ASSERT_TRUE(hit);
  // Same t by two roundings of the same formula: a few ulps (t ~ 2, the dot products of 3 terms each).
  EXPECT_NEAR(ray_in_plane_frame(g, s, l).t, hit->t, 1e-14);
  EXPECT_TRUE(std::isinf(ray_in_plane_frame(f, {0, 0, 1}, {1, 0, 0}).t));  // parallel: no threshold here
}

TEST(GeometryLabQuantities, TextbookQuadraticAndUlps) {
  SphereQuadratic q = ray_sphere_textbook(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1);
  EXPECT_EQ(q.a, 1);
  EXPECT_EQ(q.b, -10);
  EXPECT_EQ(q.c, 24);
  EXPECT_EQ(q.disc, 4);
  EXPECT_EQ(q.t0, 4);
  EXPECT_EQ(q.t1, 6);
  EXPECT_TRUE(std::isnan(ray_sphere_textbook(Ray{{0, 3, 5}, {0, 0, -1}}, {0, 0, 0}, 1).t0));  // a miss
  EXPECT_EQ(ulps_apart(1.0, 1.0), 0);
  EXPECT_EQ(ulps_apart(1.0, std::nextafter(1.0, 2.0)), 1);
  EXPECT_EQ(ulps_apart(-0.0, 0.0), 0);
  EXPECT_EQ(ulps_apart(-std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::denorm_min()), 2);
  // Far away (D = 1e4) near the silhouette the textbook near root is thousands of ulps off; the stable isn't.
  Ray far{{0, 0.999, 1e4}, {0, 0, -1}};
  auto stable = ray_sphere_roots(far, {0, 0, 0}, 1);
  ASSERT_TRUE(stable);
  EXPECT_GT(ulps_apart(ray_sphere_textbook(far, {0, 0, 0}, 1).t0, stable->x), 100);
}

TEST(GeometryLabQuantities, TorusQuarticIsTheImplicitAlongTheRay) {
  Torus torus{{0.5, -0.25, 1}, glm::normalize(glm::dvec3(0.2, 0.1, 1)), 2, 0.5};
  Ray ray{{-6, 0.3, 1.4}, {1, 0.05, -0.02}};
  double c[5];
  torus_quartic(ray, torus, c);
  for (double t : {0.0, 1.0, 3.5, 6.0}) {
    double direct = torus_implicit(torus, ray.origin + t * ray.dir);
    EXPECT_NEAR(poly_eval(c, 4, t), direct, 1e-10 * (1 + std::abs(direct))) << t;  // both ~1e3: rounding
  }
  auto hit = ray_torus(ray, torus, 0, 100);
  ASSERT_TRUE(hit);
  double roots[4];
  int n = polynomial_roots(c, 4, 0, 100, roots);
  ASSERT_GE(n, 1);
  EXPECT_NEAR(roots[0], *hit, 1e-9);  // torus_test's accuracy for ray_torus
}

TEST(GeometryLabQuantities, TriTriLineIntervalsDecideLikeTheExactTest) {
  std::array<glm::dvec3, 3> a{glm::dvec3{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  std::array<glm::dvec3, 3> b{glm::dvec3{1, 1, -1}, {1, 1, 1}, {3, -1, 0}};  // pierces a
  TriTriLine r = tri_tri_line(a, b);
  ASSERT_TRUE(r.line && r.on_a && r.on_b);
  EXPECT_EQ(r.dist_b[0] * r.dist_b[1] < 0, true);
  EXPECT_TRUE(intervals_overlap(*r.on_a, *r.on_b));
  EXPECT_TRUE(triangles_intersect_3d(a[0], a[1], a[2], b[0], b[1], b[2]));
  b = {glm::dvec3{1, 5, -1}, {1, 5, 1}, {1, 6, 0}};  // both straddle (line x = 1, z = 0): y 0..3 vs 5..5.5
  r = tri_tri_line(a, b);
  ASSERT_TRUE(r.on_a && r.on_b);
  EXPECT_FALSE(intervals_overlap(*r.on_a, *r.on_b));
  EXPECT_FALSE(triangles_intersect_3d(a[0], a[1], a[2], b[0], b[1], b[2]));
  b = {glm::dvec3{1, 1, 1}, {2, 1, 1}, {1, 2, 2}};  // all above a's plane: no intervals
  EXPECT_FALSE(tri_tri_line(a, b).on_a);
}

TEST(GeometryLabQuantities, SlabsPerAxisAndParallel) {
  Box3 box{{-1, -1, -1}, {1, 1, 1}};
  Slabs s = ray_slabs(Ray{{-3, 0.5, 0}, {1, 0.25, 0}}, box);
  EXPECT_EQ(s.axis[0].lo, 2);
  EXPECT_EQ(s.axis[0].hi, 4);
  EXPECT_EQ(s.axis[1].lo, -6);
  EXPECT_EQ(s.axis[1].hi, 2);
  EXPECT_EQ(s.axis[2].lo, -std::numeric_limits<double>::infinity());  // parallel, inside
  EXPECT_EQ(s.entry, 2);
  EXPECT_EQ(s.exit, 2);  // through the edge at (-1, 1, 0): touching
  Slabs face = ray_slabs(Ray{{-1, 0, 5}, {0, 0, -1}}, box);  // in the x = -1 face's plane: 0 * inf avoided
  EXPECT_FALSE(std::isnan(face.entry));
  EXPECT_LE(face.entry, face.exit);
  EXPECT_GT(ray_slabs(Ray{{-3, 2, 0}, {1, 0, 0}}, box).entry, ray_slabs(Ray{{-3, 2, 0}, {1, 0, 0}}, box).exit);
}

}  // namespace
}  // namespace rastray::geometry
