#include "cli/option_checks.h"

#include <unistd.h>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "common/util/errors.h"
#include "common/util/memory_budget.h"
#include "common/util/number_text.h"

namespace rastray::cli {

using rastray::shown_text;

CLI::Validator integer_in(long long lo, long long hi) {
  return CLI::Validator([lo, hi](std::string& text) { return integer_problem(text, lo, hi); },
                        std::to_string(lo) + ".." + std::to_string(hi));
}

CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator([lo, hi](std::string& text) { return number_problem(text, lo, hi); },
                        number_text(lo) + ".." + number_text(hi));
}

CLI::Validator number_at_least(double lo) {
  return CLI::Validator(
      [lo](std::string& text) { return number_problem(text, lo, std::numeric_limits<double>::max()); },
      ">= " + number_text(lo));
}

CLI::Validator memory_budget_size() {
  return CLI::Validator([](std::string& text) { return memory_budget_problem(text); }, "SIZE");
}

CLI::Validator pixel_pair() {
  return CLI::Validator(
      [](std::string& text) {
        size_t comma = text.find(',');
        bool ok = comma != std::string::npos && integer_problem(text.substr(0, comma), 0, 65535).empty() &&
                  integer_problem(text.substr(comma + 1), 0, 65535).empty();
        return ok ? std::string() : "expected X,Y (a pixel of the frame, e.g. 160,120; 0 to 65535), got " + shown_text(text);
      },
      "X,Y");
}

CLI::Validator samples_per_pixel_in(int most) {
  return CLI::Validator(
      [most](std::string& text) {
        std::string problem = integer_problem(text, 1, most);
        int n = problem.empty() ? std::stoi(text) : 0;
        int s = 1;
        while ((s + 1) * (s + 1) <= n) ++s;
        if (problem.empty() && s * s == n) return std::string();
        return "expected a square from 1 to " + std::to_string(most) + " (1, 4, 9, 16, ..., " + std::to_string(most) +
               "), got " + shown_text(text);
      },
      "1, 4, 9, 16, ...");
}

}  // namespace rastray::cli
