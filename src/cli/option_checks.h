// The command line's numbers: one rule per option, checked on the text before CLI11 converts it (so "-1"
// cannot wrap around to 2^64 - 1, "010" is not octal and "nan" or "inf" never reach a loop). A refusal
// names the option, the range it accepts and the value given: `--outer: expected an integer from 0 to ..., got -1`.
#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "common/util/number_text.h"

namespace rastray::cli {

// --threads of every command: 0 (all cores) to this many worker threads.
inline constexpr long long kMaxThreads = 256;
// Step counts (--outer, --inner, --work, --every): the largest integer a JSON number holds exactly, 2^53.
inline constexpr long long kMaxSteps = 9007199254740992;
// step --trace-limit: ten million events are about 0.7 GB in memory (72 bytes each) and 1 GB of JSON lines.
inline constexpr long long kMaxTraceEvents = 10000000;

// A decimal integer (an optional sign, digits only, no leading 0) from lo to hi.
CLI::Validator integer_in(long long lo, long long hi);
// A finite decimal number from lo to hi (nan, inf and hexadecimal floats refused).
CLI::Validator number_in(double lo, double hi);
// A finite decimal number >= lo, with no upper limit but the largest double.
CLI::Validator number_at_least(double lo);
// Samples per pixel: an s x s grid, so a square from 1 to `most`.
CLI::Validator samples_per_pixel_in(int most);

// --memory-budget: a size such as 4G or 512M (powers of 1024), or none (common/util/memory_budget.h).
CLI::Validator memory_budget_size();

// A pixel "X,Y": two integers from 0 to 65535.
CLI::Validator pixel_pair();

// The text checks themselves (common/util/number_text.h).
using rastray::integer_problem;
using rastray::number_problem;

}  // namespace rastray::cli
