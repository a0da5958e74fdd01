// One student's folder graded: read its outputs, the exact truth, every hypothesis, the attribution, and the
// four result files written all or nothing into the result folder.
#pragma once
#include <filesystem>
#include <string>

#include "cli/grade/attribution.h"
#include "cli/grade/hypotheses.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::cli::grade {

struct GradeSettings {
  LoopKind loop = LoopKind::Any;
  Tolerances tolerances;
  int threads = 0;
  MemoryBudget memory{};  // every rendering's budget (--memory-budget)
  std::string left_trace;  // --left-trace FILE: the student's trace, when not DIR/trace.jsonl
};

// The options the truth and every hypothesis are rendered with: rastray's defaults, texels sampled nearest
// (the convention the export states), on `threads` workers.
RenderOptions grading_options(const GradeSettings& settings);

struct GradeSummary {
  uint64_t pixels = 0, wrong = 0, unexplained = 0;
  std::string main_cause;  // key, empty when none
  uint64_t main_pixels = 0;
  double score = 0;
  bool passed = false;
  std::string line;  // one line for the console and the batch CSV's notes
};

// Grades `dir` for `scene` (its path `scene_name` as the report names it), writing cause_map.png, report.txt,
// grade.json and results.json into `out`. Throws InputError for unreadable outputs.
// `label` names the student in the report and the summary (the folder as given, or the --run command).
GradeSummary grade_folder(const Scene& scene, const std::string& scene_name, const std::filesystem::path& dir,
                          const std::filesystem::path& out, const GradeSettings& settings, const std::string& label);

// The result folder's files for a student whose program never produced gradable outputs (a crash, a timeout,
// garbage): score 0, the reason in the report, results.json and grade.json saying the same.
GradeSummary write_failed_grade(const std::string& scene_name, const std::string& label,
                                const std::filesystem::path& out, const std::string& reason);

}  // namespace rastray::cli::grade
