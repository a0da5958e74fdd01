// The mismatch classes (mismatch.h) in words a student can read: a short title for legends and console
// lines, and one sentence that says what happened. kMismatchNames stays the JSON/CSV identifier.
#pragma once
#include <string>

#include "compare/mismatch.h"

namespace rastray {

inline constexpr size_t kMismatchTitleMax = 22;  // characters: fits a legend line beside its count
inline constexpr size_t kMismatchExplanationMax = 90;

// "exact edge tie", "depth tie", ... ("agree" for None).
const char* mismatch_title(MismatchClass c);
// One line: what made the two sides differ at such a pixel.
const char* mismatch_explanation(MismatchClass c);
// "exact edge tie (fill_rule_edge)": the title with the identifier that summary.json uses.
std::string mismatch_title_and_name(MismatchClass c);

}  // namespace rastray
