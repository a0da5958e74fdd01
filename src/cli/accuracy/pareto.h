// The Pareto front of error against run time, with the timing noise: which variants are worth their time.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace rastray::cli {

struct PlotPoint {
  std::string label;
  double time_ms, colour_error, geometry_error;
  // The time's noise range (accuracy: the interquartile range of its runs), drawn as an error bar; < 0: none,
  // the time alone.
  double time_lo_ms = -1, time_hi_ms = -1;
  double lo() const { return time_lo_ms < 0 ? time_ms : time_lo_ms; }
  double hi() const { return time_hi_ms < 0 ? time_ms : time_hi_ms; }
};

inline constexpr double kSameError = 1e-3;  // errors within this fraction of each other count as equal

// Lowest error for its time, with the timing noise: point j puts point i off the front when j's error is
// lower and j is not measurably slower (j's time range starts at or below the end of i's), or their errors are
// equal and j is faster (measurably, or within noise with the lower median). So a point stays on the front only
// when it is measurably faster than every point with a lower error. Without ranges: the classic front (no
// faster point has a lower error). Errors within kSameError are equal. Indices in order of time.
bool dominates(const PlotPoint& j, const PlotPoint& i, bool colour);
std::vector<size_t> pareto_front(const std::vector<PlotPoint>& points, bool colour);
// For each point off the front because a point of the front is as fast within noise and better: that point (of
// lowest error, if several); SIZE_MAX for the others. Labelled "within noise of X" on the plot.
std::vector<size_t> within_noise_of(const std::vector<PlotPoint>& points, bool colour);

}  // namespace rastray::cli
