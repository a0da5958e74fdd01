// AABB overlap and the ray-box slab test (docs/stiff_cases.md, case 4).
#include "common/geometry/boxes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(GeometryBoxes, OverlapHandCases) {
  Box2 a{{0, 0}, {1, 1}};
  EXPECT_TRUE(boxes_overlap(a, Box2{{1, 1}, {2, 2}}));  // corner touching
  EXPECT_TRUE(boxes_overlap(a, Box2{{0.2, 0.2}, {0.3, 0.3}}));  // inside
  EXPECT_FALSE(boxes_overlap(a, Box2{{1.5, 0}, {2, 1}}));
  EXPECT_FALSE(boxes_overlap(a, Box2{{0, std::nextafter(1.0, 2.0)}, {1, 2}}));  // an ulp apart
  Box3 b{{0, 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(boxes_overlap(b, Box3{{1, 0, 0}, {2, 1, 1}}));  // face touching
  EXPECT_FALSE(boxes_overlap(b, Box3{{0, 0, 2}, {1, 1, 3}}));
  EXPECT_TRUE(point_in_box(glm::dvec3(1, 0.5, 0), b));
  EXPECT_FALSE(point_in_box(glm::dvec3(1, 0.5, -1e-300), b));
  EXPECT_TRUE(point_in_box(glm::dvec2(0, 1), a));
}

TEST(GeometryBoxes, RayBoxHandCases) {
  Box3 b{{-1, -1, -1}, {1, 1, 1}};
  auto h = ray_box(Ray{{0, 0, 5}, {0, 0, -1}}, b, 0, kInf);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t_near, 4);
  EXPECT_GE(h->t_far, 6);  // enlarged by exactly the slack: 2 gamma(3) ~ 6.7e-16 relative...
  EXPECT_LE(h->t_far, 6 * (1 + 1e-15));  // ...which 1e-15 bounds
  EXPECT_FALSE(ray_box(Ray{{0, 0, 5}, {0, 0, 1}}, b, 0, kInf));  // pointing away
  EXPECT_FALSE(ray_box(Ray{{0, 3, 5}, {0, 0, -1}}, b, 0, kInf));  // passes beside
  EXPECT_FALSE(ray_box(Ray{{0, 0, 5}, {0, 0, -1}}, b, 0, 3.9));  // stops short
  EXPECT_TRUE(ray_box(Ray{{0, 0, 0}, {1, 2, 3}}, b, 0, kInf));  // starts inside
  // Origin on the slab plane x = -1 with a zero x direction: 0 * inf is NaN. The ray lies in the
  // face's plane: touching, for +0 and -0 alike.
  EXPECT_TRUE(ray_box(Ray{{-1, 0, 5}, {0.0, 0, -1}}, b, 0, kInf));
  EXPECT_TRUE(ray_box(Ray{{-1, 0, 5}, {-0.0, 0, -1}}, b, 0, kInf));
  EXPECT_TRUE(ray_box(Ray{{1, 0, 5}, {-0.0, 0, -1}}, b, 0, kInf));
  EXPECT_FALSE(ray_box(Ray{{std::nextafter(1.0, 2.0), 0, 5}, {0.0, 0, -1}}, b, 0, kInf));
  // The textbook version answers by the sign of zero: +0 hits, -0 misses.
  EXPECT_TRUE(ray_box_naive(Ray{{-1, 0, 5}, {0.0, 0, -1}}, b, 0, kInf));
  EXPECT_FALSE(ray_box_naive(Ray{{-1, 0, 5}, {-0.0, 0, -1}}, b, 0, kInf));
  // Grazing a corner exactly.
  EXPECT_TRUE(ray_box(Ray{{3, 3, 3}, {-1, -1, -1}}, b, 0, kInf));
  EXPECT_TRUE(ray_box(Ray{{3, 1, 0}, {-1, 0, 0}}, b, 0, kInf));  // along the edge of the top face
}

// Exact slab test in rationals for the same double inputs; `gap` gets t_near - t_far (> 0: a miss
// by that much in t, relative to |t_far| in `rel_gap`).
bool ray_box_q(const Ray& r, const Box3& b, double t_min, double* rel_gap = nullptr) {
  Q t0 = Q(t_min), t1;
  bool t1_inf = true;
  for (int i = 0; i < 3; ++i) {
    if (r.dir[i] == 0) {
      if (r.origin[i] < b.lo[i] || r.origin[i] > b.hi[i]) return false;
      continue;
    }
    Q tn = (Q(b.lo[i]) - Q(r.origin[i])) / Q(r.dir[i]), tf = (Q(b.hi[i]) - Q(r.origin[i])) / Q(r.dir[i]);
    if (tn > tf) std::swap(tn, tf);
    if (tn > t0) t0 = tn;
    if (t1_inf || tf < t1) t1 = tf, t1_inf = false;
  }
  if (rel_gap) *rel_gap = t1_inf || t1 == 0 ? 0.0 : static_cast<double>((t0 - t1) / abs(t1));
  return t1_inf || t0 <= t1;
}

// Rays from random outside points aimed exactly at points on the box's edges and corners (grazing:
// about half truly hit). The robust test never misses a true hit; its false hits are the price of
// the 2 gamma(3) slack, so each is a miss by at most that (4 gamma(3) allowed: t_near's own rounding
// adds up to gamma(3) more). The textbook test loses grazing hits.
TEST(GeometryBoxes, GrazingRaysNeverFalselyMiss) {
  Rng rng(31);
  constexpr double kGamma3 = 3 * 0x1p-53 / (1 - 3 * 0x1p-53);
  int true_hits = 0, false_miss = 0, false_hit = 0, false_hit_beyond_slack = 0, naive_false_miss = 0, n = 0;
  for (int i = 0; i < 40000; ++i, ++n) {
    Box3 b{rng.vec3(-2, 0), rng.vec3(0.1, 2)};
    glm::dvec3 target;
    for (int k = 0; k < 3; ++k) target[k] = rng.integer(0, 1) ? b.lo[k] : b.hi[k];  // a corner...
    if (i % 4) {  // ...or a point on an edge through it
      int k = rng.integer(0, 2);
      target[k] = b.lo[k] + rng.uniform(0, 1) * (b.hi[k] - b.lo[k]);
    }
    glm::dvec3 o = rng.unit3() * rng.uniform(4, 20);
    if (i % 7 == 0) o[rng.integer(0, 2)] = target[rng.integer(0, 2)];  // origin on a slab plane
    Ray ray{o, target - o};
    if (i % 11 == 0) ray.dir[rng.integer(0, 2)] = 0;  // a zero component
    double rel_gap = 0;
    bool ref = ray_box_q(ray, b, 0, &rel_gap);
    bool got = ray_box(ray, b, 0, kInf).has_value();
    true_hits += ref;
    false_miss += ref && !got;
    false_hit += !ref && got;
    false_hit_beyond_slack += !ref && got && rel_gap > 4 * kGamma3;
    naive_false_miss += ref && !ray_box_naive(ray, b, 0, kInf);
  }
  std::printf("  grazing rays: %d of %d truly hit; robust false misses %d, false hits %d; naive false misses %d\n",
              true_hits, n, false_miss, false_hit, naive_false_miss);
  EXPECT_EQ(false_miss, 0);
  EXPECT_EQ(false_hit_beyond_slack, 0);
  EXPECT_GT(naive_false_miss, 0);  // what the slack is for
}

}  // namespace
}  // namespace rastray::geometry
