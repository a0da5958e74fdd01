#include "cli/bench/stats.h"

#include <algorithm>
#include <chrono>

namespace rastray::bench {

Stats stats_of(std::vector<double> seconds) {
  Stats s;
  s.runs = int(seconds.size());
  if (seconds.empty()) return s;
  std::sort(seconds.begin(), seconds.end());
  size_t n = seconds.size();
  s.median = n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
  s.min = seconds.front();
  s.max = seconds.back();
  return s;
}

Stats measure_reported(int warmup, int runs, const std::function<double()>& body) {
  for (int i = 0; i < warmup; ++i) body();
  std::vector<double> seconds;
  for (int i = 0; i < runs; ++i) seconds.push_back(body());
  return stats_of(seconds);
}

Stats measure(int warmup, int runs, const std::function<void()>& body) {
  return measure_reported(warmup, runs, [&] {
    auto start = std::chrono::steady_clock::now();
    body();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
}

}  // namespace rastray::bench
