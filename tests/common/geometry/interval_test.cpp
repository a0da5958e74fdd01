// 1D: point in interval, interval overlap in lo/hi and midpoint/radius form (docs/stiff_cases.md, cases 1 and 2).
#include "common/geometry/interval.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Q;
using test::Rng;

TEST(GeometryInterval, HandCases) {
  Interval<double> a{1, 2};
  EXPECT_TRUE(point_in_interval(1.0, a));  // closed: ends count
  EXPECT_TRUE(point_in_interval(1.5, a));
  EXPECT_FALSE(point_in_interval(2.0000000001, a));
  EXPECT_TRUE(intervals_overlap(a, {2, 3}));  // touching
  EXPECT_TRUE(intervals_overlap(a, {1.2, 1.3}));  // inside
  EXPECT_FALSE(intervals_overlap(a, {std::nextafter(2.0, 3.0), 3}));  // one ulp apart
  EXPECT_TRUE(intervals_overlap(a, {2, 2}));  // degenerate interval on the end
  auto m = to_mid_radius(a);
  EXPECT_EQ(m.mid, 1.5);
  EXPECT_EQ(m.rad, 0.5);
  EXPECT_TRUE(intervals_overlap_mid_radius(m, to_mid_radius(Interval<double>{2, 3})));
  EXPECT_FALSE(intervals_overlap_mid_radius(MidRadius<double>{0, 1}, MidRadius<double>{3, 1.5}));
}

// docs/stiff_cases.md, case 2: [3e38, 3.2e38] in float. (a + b) / 2 overflows to inf; std::midpoint does not.
TEST(GeometryInterval, HugeFloatIntervalsDoNotOverflow) {
  Interval<float> a{3e38f, 3.2e38f}, b{3.2e38f, 3.4e38f};
  volatile float lo = a.lo, hi = a.hi;  // volatile: keep the compiler from folding the overflow away
  float naive_mid = (lo + hi) / 2;
  EXPECT_TRUE(std::isinf(naive_mid));
  MidRadius<float> ma = to_mid_radius(a), mb = to_mid_radius(b);
  EXPECT_TRUE(std::isfinite(ma.mid) && std::isfinite(ma.rad));
  EXPECT_LE(double(ma.mid) - ma.rad, double(a.lo));  // contains the original
  EXPECT_GE(double(ma.mid) + ma.rad, double(a.hi));
  EXPECT_TRUE(intervals_overlap_mid_radius(ma, mb));  // touching at 3.2e38
  EXPECT_TRUE(intervals_overlap(a, b));
  // Opposite huge doubles: the difference of midpoints overflows unless scaled first.
  const double big = std::numeric_limits<double>::max();
  EXPECT_FALSE(intervals_overlap_mid_radius(MidRadius<double>{big, big / 4}, MidRadius<double>{-big, big / 4}));
  EXPECT_TRUE(intervals_overlap_mid_radius(MidRadius<double>{big, big}, MidRadius<double>{-big, big}));
}

// docs/stiff_cases.md, case 1: touching pairs [a, b], [b, c]. Naive float midpoint/radius calls many of them disjoint;
// lo/hi comparisons and the derived (rounded-up) midpoint/radius with the exact test never do.
TEST(GeometryInterval, TouchingPairsStayTouching) {
  Rng rng(11);
  constexpr int kPairs = 100000;
  int naive_disjoint = 0, lohi_disjoint = 0, derived_disjoint = 0;
  for (int i = 0; i < kPairs; ++i) {
    float v[3] = {float(rng.uniform(-1e3, 1e3)), float(rng.uniform(-1e3, 1e3)), float(rng.uniform(-1e3, 1e3))};
    std::sort(v, v + 3);
    Interval<float> a{v[0], v[1]}, b{v[1], v[2]};
    MidRadius<float> na{(a.lo + a.hi) / 2, (a.hi - a.lo) / 2}, nb{(b.lo + b.hi) / 2, (b.hi - b.lo) / 2};
    naive_disjoint += !intervals_overlap_mid_radius_naive(na, nb);
    lohi_disjoint += !intervals_overlap(a, b);
    derived_disjoint += !intervals_overlap_mid_radius(to_mid_radius(a), to_mid_radius(b));
  }
  std::printf("  touching float pairs called disjoint: naive midpoint/radius %.1f%%, lo/hi %d, derived+exact %d\n",
              100.0 * naive_disjoint / kPairs, lohi_disjoint, derived_disjoint);
  EXPECT_EQ(lohi_disjoint, 0);
  EXPECT_EQ(derived_disjoint, 0);
  EXPECT_GT(naive_disjoint, 0);  // the failure the robust forms exist for
}

// The exact midpoint/radius test against rationals, on random and on nearly touching inputs
// (radii chosen so the gap is within a few ulps of zero), float and double, any magnitude.
TEST(GeometryInterval, MidRadiusMatchesExactRationals) {
  Rng rng(12);
  int disagree = 0;
  for (int i = 0; i < 20000; ++i) {
    double scale = std::ldexp(1.0, rng.integer(-60, 1000));
    double ma = rng.uniform(-1, 1) * scale, mb = rng.uniform(-1, 1) * scale;
    double ra = std::abs(rng.uniform(0, 1)) * scale, rb;
    if (i % 2) {
      rb = rng.uniform(0, 1) * scale;
    } else {  // touching up to rounding, then nudged by a few ulps either way
      rb = std::abs(std::abs(ma - mb) - ra);
      for (int k = rng.integer(0, 2); k > 0; --k) rb = std::nextafter(rb, rng.integer(0, 1) ? 0.0 : 1e308);
    }
    bool ref = abs(Q(ma) - Q(mb)) <= Q(ra) + Q(rb);
    disagree += intervals_overlap_mid_radius(MidRadius<double>{ma, ra}, MidRadius<double>{mb, rb}) != ref;
    float fa = float(ma / scale * 1e30), fb = float(mb / scale * 1e30), fra = float(ra / scale * 1e30),
          frb = float(rb / scale * 1e30);
    bool ref_f = abs(Q(fa) - Q(fb)) <= Q(fra) + Q(frb);
    disagree += intervals_overlap_mid_radius(MidRadius<float>{fa, fra}, MidRadius<float>{fb, frb}) != ref_f;
  }
  EXPECT_EQ(disagree, 0);
}

// to_mid_radius always contains the interval it came from (exactly), float and double.
TEST(GeometryInterval, DerivedMidRadiusContainsOriginal) {
  Rng rng(13);
  int violations = 0;
  for (int i = 0; i < 20000; ++i) {
    double scale = std::ldexp(1.0, rng.integer(-100, 1020));
    double x = rng.uniform(-1, 1) * scale, y = rng.uniform(-1, 1) * scale;
    Interval<double> d{std::min(x, y), std::max(x, y)};
    auto m = to_mid_radius(d);
    violations += !(Q(m.mid) - Q(m.rad) <= Q(d.lo) && Q(m.mid) + Q(m.rad) >= Q(d.hi));
    Interval<float> f{float(std::min(x, y) / scale * 1e38), float(std::max(x, y) / scale * 1e38)};
    auto mf = to_mid_radius(f);
    violations += !(Q(mf.mid) - Q(mf.rad) <= Q(f.lo) && Q(mf.mid) + Q(mf.rad) >= Q(f.hi));
  }
  EXPECT_EQ(violations, 0);
}

}  // namespace
}  // namespace rastray::geometry
