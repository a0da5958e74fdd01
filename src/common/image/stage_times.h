// Where a frame's time went, stage by stage (set-up, shadow maps, main pass, shading; acceleration build,
// primary rays, shadow rays), so a time says what it is made of and not only how long it was.
#pragma once
#include <chrono>
#include <string>
#include <vector>

namespace rastray {

struct StageTime {
  std::string name;
  double seconds = 0;  // wall clock
};
using StageTimes = std::vector<StageTime>;

// Laps on the wall clock: lap(stages, name) appends the time since the last lap (or since construction).
class StageClock {
 public:
  void lap(StageTimes& stages, std::string name) {
    auto now = std::chrono::steady_clock::now();
    stages.push_back({std::move(name), std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

inline double stage_sum(const StageTimes& stages) {
  double sum = 0;
  for (const StageTime& s : stages) sum += s.seconds;
  return sum;
}

}  // namespace rastray
