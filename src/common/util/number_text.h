// Numbers as people type them, checked on the text before any conversion: "-1" cannot wrap around to
// 2^64 - 1, "010" is not octal, and "nan", "inf" or hexadecimal floats never reach a loop. The command
// line's options and the per-side settings (KEY=VALUE) both use these rules.
#pragma once
#include <string>

namespace rastray {

// "" when `text` is a decimal integer from lo to hi, else what is wrong ("expected ..., got TEXT").
std::string integer_problem(const std::string& text, long long lo, long long hi);
// "" when `text` is a finite decimal number from lo to hi, else what is wrong.
std::string number_problem(const std::string& text, double lo, double hi);
// A value as the user typed it, cut short when it is long (its control characters are escaped where the
// message is printed: one_line, errors.h).
std::string shown_text(const std::string& text);
// A limit as people write it: 255, 0.5, 1e+15.
std::string number_text(double v);

}  // namespace rastray
