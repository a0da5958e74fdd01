// rastray accuracy's time you can trust: the interleaved timing rounds and the Pareto rule with noise.
#include <gtest/gtest.h>

#include <cstdint>

#include "cli/accuracy/pareto.h"
#include "cli/accuracy/timing.h"

namespace rastray::cli {
namespace {

TEST(AccuracyTiming, RangeOfKnownSamples) {
  const TimeRange t = time_range({5, 1, 3, 2, 4});
  EXPECT_EQ(t.runs, 5);
  EXPECT_EQ(t.min, 1);
  EXPECT_EQ(t.max, 5);
  EXPECT_EQ(t.median, 3);
  EXPECT_EQ(t.q1, 2);
  EXPECT_EQ(t.q3, 4);
  EXPECT_DOUBLE_EQ(t.relative_iqr(), 2.0 / 3.0);
}

// Round-robin: every round visits the unsettled variants in order, so a slow spell hits all of them; a steady
// variant settles after min_runs, a noisy one runs on to the round cap.
TEST(AccuracyTiming, RoundsInterleaveAndStopWhenSettled) {
  std::vector<size_t> order;
  std::vector<int> noisy_calls(1, 0);
  auto run = [&](size_t i) {
    order.push_back(i);
    if (i == 0) return 0.010;  // steady
    return (noisy_calls[0]++ % 2) ? 0.010 : 0.030;  // jumps between 10 and 30 ms
  };
  TimingRule rule;
  rule.min_runs = 5;
  rule.max_rounds = 9;
  const std::vector<TimeRange> t = interleaved_times(2, run, rule);
  EXPECT_EQ(t[0].runs, 5);
  EXPECT_EQ(t[1].runs, 9);
  ASSERT_GE(order.size(), 10u);
  for (size_t k = 0; k < 10; ++k) EXPECT_EQ(order[k], k % 2) << k;  // the first five rounds alternate
  for (const TimeRange& r : t) {
    EXPECT_LE(r.min, r.q1);
    EXPECT_LE(r.q1, r.median);
    EXPECT_LE(r.median, r.q3);
    EXPECT_LE(r.q3, r.max);
  }
}

PlotPoint point(const char* label, double error, double median, double lo, double hi) {
  return {label, median, error, error, lo, hi};
}

// The case that misled: "affine" has the worst error and a median below "raster"'s, within noise. The classic
// front took it as the fastest trade-off; with the noise it is off the front, "within noise of raster".
TEST(AccuracyPareto, OverlappingRangesAreWithinNoise) {
  const std::vector<PlotPoint> pts = {point("raster", 10, 20, 18, 23),    // 0
                                      point("affine", 67, 16, 15, 19),    // 1: faster median, ranges overlap
                                      point("z float", 10, 21, 19, 24),   // 2: same error, within noise
                                      point("16spp", 2, 400, 390, 410)};  // 3: better, measurably slower
  EXPECT_EQ(pareto_front(pts, true), (std::vector<size_t>{0, 3}));  // in order of time
  const std::vector<size_t> noise = within_noise_of(pts, true);
  EXPECT_EQ(noise, (std::vector<size_t>{SIZE_MAX, 0, 0, SIZE_MAX}));  // affine and z float: within noise of raster
  // Once affine is measurably faster (its range ends before raster's starts), it is a trade-off again...
  std::vector<PlotPoint> apart = pts;
  apart[1] = point("affine", 67, 14, 13, 15);
  EXPECT_EQ(pareto_front(apart, true), (std::vector<size_t>{1, 0, 3}));
  EXPECT_EQ(within_noise_of(apart, true)[1], SIZE_MAX);
  // ... until a point as fast within noise has a lower error.
  apart.push_back(point("sphere 8", 40, 14.5, 14, 16));
  EXPECT_EQ(pareto_front(apart, true), (std::vector<size_t>{4, 0, 3}));
  EXPECT_EQ(within_noise_of(apart, true)[1], 4u);
}

// Errors within 0.1 % are the same error: the float variant's 7.5001 does not buy it a place on the front.
TEST(AccuracyPareto, ErrorsWithinATenthOfAPercentAreEqual) {
  const std::vector<PlotPoint> pts = {point("rt f64", 7.5, 9.5, 9.4, 9.6), point("rt f32", 7.4999, 15.7, 15.6, 15.8),
                                      point("rt 4spp", 1.8, 44, 43.8, 44.1)};
  EXPECT_EQ(pareto_front(pts, true), (std::vector<size_t>{0, 2}));
}

// Without ranges the rule is the classic front: no faster point has a lower error.
TEST(AccuracyPareto, WithoutRangesTheClassicFront) {
  const std::vector<PlotPoint> pts = {{"a", 10, 5, 0}, {"b", 20, 3, 0}, {"c", 30, 4, 0}, {"d", 40, 1, 0},
                                      {"e", 40, 1, 0}};
  EXPECT_EQ(pareto_front(pts, true), (std::vector<size_t>{0, 1, 3}));
  for (size_t n : within_noise_of(pts, true)) EXPECT_TRUE(n == SIZE_MAX || n == 3) << n;
}

}  // namespace
}  // namespace rastray::cli
