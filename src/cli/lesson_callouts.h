// The quantities a lesson step's call-out may name (docs/lessons.md, "Call-outs"): paths into the step's
// numbers, the same names and values as `rastray compare`'s summary.json (and `rastray step`'s state, and
// a lab page's numbers). viewer/lesson_numbers.h computes them; this is the reader's check of the name.
#pragma once
#include <string>
#include <vector>

#include "viewer/lesson.h"

namespace rastray::cli {

// "" when `path` names a quantity of a step in state `s`; otherwise what was expected, in words.
std::string callout_problem(const std::string& path, const viewer::LessonStep& s);
// Every quantity a side-by-side step can name (render: false; stepping: true), for the docs and the message.
std::vector<std::string> callout_quantities(bool stepping);

}  // namespace rastray::cli
