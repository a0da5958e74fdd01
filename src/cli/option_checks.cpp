#include "cli/option_checks.h"

#include <unistd.h>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "common/util/errors.h"

namespace rastray::cli {

namespace {

// A value as the user typed it, cut short when it is long (an error is one short line).
std::string shown(const std::string& text) {
  std::string s = text.size() > 40 ? text.substr(0, 40) + "..." : text;
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return s;
}

// A limit as people write it: 255, 0.5, 1e+15.
std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

bool decimal_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

std::string integer_problem(const std::string& text, long long lo, long long hi) {
  std::string expected =
      "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + shown(text);
  std::string_view digits(text);
  bool negative = !digits.empty() && digits[0] == '-';
  if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) digits.remove_prefix(1);
  if (!decimal_digits(digits)) return expected;
  if (digits.size() > 1 && digits[0] == '0') return expected + " (no leading 0: it would be read as octal)";
  long long value = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size()) return expected;  // beyond 2^63: out of any range
  if (negative) value = -value;
  return value < lo || value > hi ? expected : "";
}

std::string number_problem(const std::string& text, double lo, double hi) {
  std::string range = hi == std::numeric_limits<double>::max()
                          ? "a finite number >= " + number_text(lo)
                          : "a number from " + number_text(lo) + " to " + number_text(hi);
  std::string expected = "expected " + range + ", got " + shown(text);
  // Decimal only: strtod would also take "nan", "inf" and "0x1p4".
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return expected;
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return expected;
  return value < lo || value > hi ? expected : "";
}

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

CLI::Validator pixel_pair() {
  return CLI::Validator(
      [](std::string& text) {
        size_t comma = text.find(',');
        bool ok = comma != std::string::npos && integer_problem(text.substr(0, comma), 0, 65535).empty() &&
                  integer_problem(text.substr(comma + 1), 0, 65535).empty();
        return ok ? std::string() : "expected X,Y (a pixel of the frame, e.g. 160,120; 0 to 65535), got " + shown(text);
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
               "), got " + shown(text);
      },
      "1, 4, 9, 16, ...");
}

}  // namespace rastray::cli
