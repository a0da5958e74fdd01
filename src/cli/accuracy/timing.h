// Run times you can compare: every variant timed as the median of interleaved runs (round-robin over the
// variants, so a slow spell of a shared machine falls on all of them alike), with the spread reported.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rastray::cli {

// The spread of one variant's run times, in seconds.
struct TimeRange {
  double median = 0, q1 = 0, q3 = 0, min = 0, max = 0;  // q1, q3: the quartiles (linear interpolation)
  int runs = 0;
  double relative_iqr() const { return median > 0 ? (q3 - q1) / median : 0; }
};
TimeRange time_range(std::vector<double> seconds);
// {"median", "q1", "q3", "min", "max", "runs"}.
nlohmann::json to_json(const TimeRange& t);

// When to stop timing: every variant has at least min_runs and its interquartile range is within
// max_relative_iqr of its median, or max_rounds rounds are done, or the rounds have taken budget_s.
struct TimingRule {
  int min_runs = 5, max_rounds = 15;  // with max_rounds below min_runs, every variant runs max_rounds times
  double max_relative_iqr = 0.10;
  double budget_s = 20;
};

// The time axis's words with the threads the runs had (`requested` as --threads gives it, 0: all cores):
// "run time (ms, 1 thread; median, ...)". `what` is what was timed ("run time", "run time of the shapes alone").
std::string run_time_label(int requested, const std::string& what = "run time", bool median = true);

// The rule in words, for the report: "median of interleaved rounds until ...".
std::string timing_rule_words(const TimingRule& rule);

// Times `count` variants: round r runs each variant not yet settled once (run(i) returns its time in
// seconds), in order; a variant settles when it has min_runs and its range is within the rule.
std::vector<TimeRange> interleaved_times(size_t count, const std::function<double(size_t)>& run,
                                         const TimingRule& rule = {});

}  // namespace rastray::cli
