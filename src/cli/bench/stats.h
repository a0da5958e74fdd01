// Repeated timing: warm-up runs, then the median, min and max of several runs (a shared machine is noisy).
#pragma once
#include <functional>
#include <vector>

namespace rastray::bench {

struct Stats {
  double median = 0, min = 0, max = 0;  // seconds
  int runs = 0;
};

// The statistics of a list of run times (seconds).
Stats stats_of(std::vector<double> seconds);
// Runs `body` `warmup` times untimed, then `runs` times timed with a steady clock.
Stats measure(int warmup, int runs, const std::function<void()>& body);
// As measure(), but `body` reports its own time (e.g. a renderer's time_s, which leaves out loading).
Stats measure_reported(int warmup, int runs, const std::function<double()>& body);

}  // namespace rastray::bench
