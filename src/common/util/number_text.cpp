#include "common/util/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string_view>

namespace rastray {

namespace {
bool decimal_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}
}  // namespace

std::string shown_text(const std::string& text) {
  if (text.size() <= 40) return text;
  size_t cut = 40;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return text.substr(0, cut) + "...";
}

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string integer_problem(const std::string& text, long long lo, long long hi) {
  std::string expected =
      "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + shown_text(text);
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
  std::string expected = "expected " + range + ", got " + shown_text(text);
  // Decimal only: strtod would also take "nan", "inf" and "0x1p4".
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return expected;
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return expected;
  return value < lo || value > hi ? expected : "";
}

}  // namespace rastray
