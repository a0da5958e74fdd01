// 2D line-line and segment-segment (docs/stiff_cases.md, case 3).
#include "common/geometry/lines2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;
using test::segments_intersect_q;

TEST(GeometryLines2d, LineLineHandCases) {
  auto h = line_line_2d({0, 0}, {1, 0}, {0, 1}, {0, -1});  // x axis and y axis
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 0);
  EXPECT_EQ(h->s, 1);
  h = line_line_2d({0, 0}, {2, 2}, {4, 0}, {-1, 1});
  ASSERT_TRUE(h);
  EXPECT_DOUBLE_EQ(h->t, 1);
  EXPECT_DOUBLE_EQ(h->point.x, 2);
  EXPECT_FALSE(line_line_2d({0, 0}, {1, 1}, {0, 1}, {2, 2}));  // parallel
  EXPECT_FALSE(line_line_2d({0, 0}, {1, 1}, {3, 3}, {-1, -1}));  // coincident
  EXPECT_FALSE(line_line_2d({0, 0}, {0, 0}, {3, 3}, {-1, 1}));  // no direction
  EXPECT_FALSE(line_line_2d({0, 0}, {1, 0}, {0, 1}, {1, 1e-13}));  // below the relative threshold
  EXPECT_TRUE(line_line_2d({0, 0}, {1e-150, 0}, {0, 1}, {0, 1e-150}));  // tiny but perpendicular: scale-free
  // (1e-200 would underflow: the products in n.u leave the double range, a limit of double itself)
  EXPECT_TRUE(directions_parallel_2d({0.1, 0.3}, {0.2, 0.6}) == (Q(0.1) * Q(0.6) == Q(0.3) * Q(0.2)));
  EXPECT_TRUE(directions_parallel_2d({1, 3}, {-2, -6}));
  EXPECT_FALSE(directions_parallel_2d({1, 3}, {2, 6.000000000000001}));
}

TEST(GeometryLines2d, SegmentHandCases) {
  using R = SegmentRelation;
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 2}, {0, 2}, {2, 0}).relation, R::Crossing);
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 2}, {0, 2}, {2, 0}).point, glm::dvec2(1, 1));
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {1, 0}, {1, 5}).relation, R::Touching);  // T junction
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {1, 0}, {1, 5}).point, glm::dvec2(1, 0));
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {2, 0}, {3, 1}).relation, R::Touching);  // shared end
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {1, 0}, {3, 0}).relation, R::CollinearOverlap);
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {3, 0}, {4, 0}).relation, R::Disjoint);  // collinear, apart
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {0, 1}, {2, 1}).relation, R::Disjoint);  // parallel
  EXPECT_EQ(segment_segment_2d({0, 0}, {2, 0}, {1, 1}, {1, 0.5}).relation, R::Disjoint);  // would cross if longer
  EXPECT_TRUE(segments_intersect_2d({1, 0}, {1, 0}, {0, 0}, {2, 0}));  // point on segment
  EXPECT_FALSE(segments_intersect_2d({1, 1e-300}, {1, 1e-300}, {0, 0}, {2, 0}));  // point just off it
  EXPECT_TRUE(segments_intersect_2d({1, 1}, {1, 1}, {1, 1}, {1, 1}));  // two equal points
  EXPECT_TRUE(point_on_segment_2d({0.5, 0.5}, {0, 0}, {1, 1}));
  EXPECT_FALSE(point_on_segment_2d({1.5, 1.5}, {0, 0}, {1, 1}));
}

TEST(GeometryLines2d, SegmentsMatchExactOnRandomAndDegenerate) {
  Rng rng(21);
  int disagree = 0, hits = 0, n = 0;
  for (int i = 0; i < 30000; ++i, ++n) {
    glm::dvec2 a0, a1, b0, b1;
    switch (i % 3) {
      case 0:  // random
        a0 = rng.vec2(-1, 1), a1 = rng.vec2(-1, 1), b0 = rng.vec2(-1, 1), b1 = rng.vec2(-1, 1);
        break;
      case 1:  // small integer grid: touching, collinear, repeated points
        a0 = rng.grid2(3), a1 = rng.grid2(3), b0 = rng.grid2(3), b1 = rng.grid2(3);
        break;
      default: {  // an end of b on segment a up to rounding, nudged by an ulp
        a0 = rng.vec2(-1, 1), a1 = rng.vec2(-1, 1), b1 = rng.vec2(-1, 1);
        b0 = a0 + rng.uniform(0, 1) * (a1 - a0);
        if (rng.integer(0, 1)) b0.y = std::nextafter(b0.y, rng.integer(0, 1) ? 2.0 : -2.0);
      }
    }
    bool ref = segments_intersect_q(a0, a1, b0, b1);
    hits += ref;
    disagree += segments_intersect_2d(a0, a1, b0, b1) != ref;
    disagree += (segment_segment_2d(a0, a1, b0, b1).relation != SegmentRelation::Disjoint) != ref;
  }
  EXPECT_GT(hits, n / 10);
  EXPECT_LT(hits, n - n / 10);
  EXPECT_EQ(disagree, 0);
}

// t = n.(q - p) / n.u against the exact rational t. The bound: the numerator and denominator are
// 2x2 determinants of rounded inputs, abs. error <= 4 eps |q - p| |w| and 3 eps |u| |w| to first order,
// so |t - t*| <= (eps / |sin angle|) (3 |t*| + 4 |q - p| / |u|); asserted with a factor 2 margin.
TEST(GeometryLines2d, LineLineErrorBoundedByConditioning) {
  Rng rng(22);
  constexpr double kEps = 0x1p-53;
  int violations = 0;
  double worst_at[4] = {0, 0, 0, 0};
  const double angles[4] = {1e-1, 1e-4, 1e-7, 1e-10};
  for (int i = 0; i < 20000; ++i) {
    int ai = i % 4;
    double base = rng.uniform(0, 6.283), ang = angles[ai] * rng.uniform(0.5, 2);
    glm::dvec2 p = rng.vec2(-10, 10), q = rng.vec2(-10, 10);
    glm::dvec2 u = rng.uniform(0.1, 10) * glm::dvec2(std::cos(base), std::sin(base));
    glm::dvec2 w = rng.uniform(0.1, 10) * glm::dvec2(std::cos(base + ang), std::sin(base + ang));
    auto h = line_line_2d(p, u, q, w);
    if (!h) continue;
    Q den = Q(u.x) * Q(w.y) - Q(u.y) * Q(w.x);
    Q qpx = Q(q.x) - Q(p.x), qpy = Q(q.y) - Q(p.y);
    Q t = (qpx * Q(w.y) - qpy * Q(w.x)) / den;
    double t_exact = static_cast<double>(t);
    double sin_angle = std::abs(static_cast<double>(den)) / (glm::length(u) * glm::length(w));
    double bound = 2 * kEps / sin_angle * (3 * std::abs(t_exact) + 4 * glm::length(q - p) / glm::length(u));
    double err = std::abs(h->t - t_exact);
    violations += err > bound;
    worst_at[ai] = std::max(worst_at[ai], err / (std::abs(t_exact) + glm::length(q - p) / glm::length(u)));
  }
  std::printf("  line-line worst relative error of t at angle 1e-1 / 1e-4 / 1e-7 / 1e-10: %.1e / %.1e / %.1e / %.1e\n",
              worst_at[0], worst_at[1], worst_at[2], worst_at[3]);
  EXPECT_EQ(violations, 0);
}

}  // namespace
}  // namespace rastray::geometry
