// What `rastray grade` writes for a student and a course platform: the per-pixel cause map (PNG with a
// legend), a report in plain words, grade.json (everything, for tools), and Gradescope's results.json
// with the scoring rule of docs/grading.md.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "cli/grade/attribution.h"
#include "cli/grade/student_outputs.h"
#include "cli/grade/trace_lockstep.h"
#include "cli/grade/truth.h"
#include "common/image/image8.h"

namespace rastray::cli::grade {

struct GradeContext {
  std::string scene, dir;
  const Truth& truth;
  const StudentOutputs& student;
  const Attribution& attribution;
  Tolerances tolerances;
  const Lockstep* lockstep = nullptr;  // when the student wrote a trace
};

// The score out of 100 and its parts (docs/grading.md, "Scoring"): image 70, primitive ids 20, depth 10.
struct Score {
  double image = 0, prim = 0, depth = 0;
  double total() const { return image + prim + depth; }
  bool passed = false;  // no wrong pixel in anything the student wrote
};
Score score_of(const GradeContext& g);

Image8 cause_map(const GradeContext& g);
std::string report_text(const GradeContext& g);
nlohmann::json grade_json(const GradeContext& g);
nlohmann::json gradescope_json(const GradeContext& g);

}  // namespace rastray::cli::grade
