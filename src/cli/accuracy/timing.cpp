#include "cli/accuracy/timing.h"

#include "common/util/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rastray::cli {

namespace {
// The q-quantile of sorted values, linear between the two nearest (q = 0.5: the median).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  double at = q * double(sorted.size() - 1);
  size_t below = size_t(std::floor(at)), above = std::min(sorted.size() - 1, below + 1);
  return sorted[below] + (at - double(below)) * (sorted[above] - sorted[below]);
}

bool settled(const std::vector<double>& seconds, const TimingRule& rule) {
  return int(seconds.size()) >= rule.min_runs && time_range(seconds).relative_iqr() <= rule.max_relative_iqr;
}
}  // namespace

TimeRange time_range(std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  TimeRange t;
  t.runs = int(seconds.size());
  if (seconds.empty()) return t;
  t.min = seconds.front();
  t.max = seconds.back();
  t.median = quantile(seconds, 0.5);
  t.q1 = quantile(seconds, 0.25);
  t.q3 = quantile(seconds, 0.75);
  return t;
}

nlohmann::json to_json(const TimeRange& t) {
  return {{"median", t.median}, {"q1", t.q1}, {"q3", t.q3}, {"min", t.min}, {"max", t.max}, {"runs", t.runs}};
}

std::string timing_rule_words(const TimingRule& rule) {
  return "median of interleaved rounds until each variant's interquartile range is within " +
         std::to_string(int(std::lround(rule.max_relative_iqr * 100))) + " % of its median (" +
         std::to_string(rule.min_runs) + " runs at least, " + std::to_string(rule.max_rounds) + " rounds at most, " +
         std::to_string(int(rule.budget_s)) + " s of rounds at most once each has 3)";
}

std::vector<TimeRange> interleaved_times(size_t count, const std::function<double(size_t)>& run,
                                         const TimingRule& rule) {
  std::vector<std::vector<double>> seconds(count);
  const auto start = std::chrono::steady_clock::now();
  auto spent = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  for (int round = 0; round < rule.max_rounds; ++round) {
    bool all_settled = true;
    for (size_t i = 0; i < count; ++i) {
      if (settled(seconds[i], rule)) continue;
      all_settled = false;
      seconds[i].push_back(run(i));
    }
    // Past the budget the rounds stop, but not before every variant has 3 runs (a median and a range).
    bool enough = std::all_of(seconds.begin(), seconds.end(), [](const auto& s) { return s.size() >= 3; });
    if (all_settled || (enough && spent() > rule.budget_s)) break;
  }
  std::vector<TimeRange> ranges;
  for (const auto& s : seconds) ranges.push_back(time_range(s));
  return ranges;
}

std::string run_time_label(int requested, const std::string& what, bool median) {
  const int threads = resolve_threads(requested);
  return what + " (ms, " + std::to_string(threads) + (threads == 1 ? " thread" : " threads") +
         (requested == 0 ? ", all cores" : "") +
         (median ? "; median, bar: interquartile range of interleaved runs)" : ")");
}

}  // namespace rastray::cli
