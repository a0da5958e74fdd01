// The bench results as a table (stdout), JSON and CSV, and the targets: met or not, in numbers.
#pragma once
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "cli/bench/suite.h"

namespace rastray::bench {

// "12.3 ms", "850 us", "1.20 s".
std::string time_text(double seconds);

// One target of issue 8 on one scene: e.g. primary rays at most 1.0x Embree.
struct Target {
  std::string what;  // "primary rays / embree"
  double value = 0;  // the measured ratio or speed-up
  double limit = 0;
  bool at_most = true;  // value <= limit (a ratio) or value >= limit (a speed-up)
  double milestone = 0;  // 0: none
  bool met() const { return at_most ? value <= limit : value >= limit; }
  bool milestone_met() const { return milestone > 0 && (at_most ? value <= milestone : value >= milestone); }
};
std::vector<Target> targets(const SceneBench& b);

void print_table(std::ostream& out, const SceneBench& b);
nlohmann::json bench_json(const SceneBench& b);
std::string csv_header();
std::string csv_rows(const SceneBench& b);

}  // namespace rastray::bench
