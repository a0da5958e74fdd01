#include "cli/lesson_callouts.h"

#include <algorithm>
#include <array>

#include "common/image/cost_map.h"
#include "compare/mismatch.h"

namespace rastray::cli {

namespace {
const std::vector<std::string> kCounters = {"intersection_tests", "depth_tests_passed", "depth_tests_failed",
                                            "shadow_rays",        "bvh_nodes_visited",  "triangles_setup",
                                            "triangles_culled",   "block_tests"};

void add_verdicts(std::vector<std::string>& out, const std::string& prefix) {
  for (size_t v = 1; v < std::size(kVerdictNames); ++v) out.push_back(prefix + kVerdictNames[v]);
}

// What a full render of the two sides can be asked: diff, mismatch_classes, each side's counters and cost.
std::vector<std::string> render_quantities() {
  std::vector<std::string> out;
  for (const char* k : {"pixels", "covered_a", "covered_b", "coverage_mismatch", "prim_mismatch", "depth_compared",
                        "depth_mismatch", "depth_abs.mean", "depth_abs.rms", "depth_abs.max", "depth_abs.p99",
                        "depth_rel.mean", "depth_rel.max", "color.max", "color.psnr"})
    out.push_back(std::string("diff.") + k);
  add_verdicts(out, "diff.referee.");
  for (size_t k = 1; k < std::size(kDisagreementNames); ++k)
    add_verdicts(out, std::string("diff.referee_by_kind.") + kDisagreementNames[k] + ".");
  for (size_t c = 1; c < kMismatchNames.size(); ++c) out.push_back(std::string("mismatch_classes.") + kMismatchNames[c]);
  out.push_back("mismatch_classes.shadow_wrong_side.left");
  out.push_back("mismatch_classes.shadow_wrong_side.right");
  for (const char* side : {"left.", "right."}) {
    out.push_back(std::string(side) + "covered");
    for (const std::string& k : kCounters) out.push_back(side + std::string("counters.") + k);
    for (std::string_view kind : kCostKindNames)
      for (const char* f : {"mean", "p99", "max", "total"})
        out.push_back(side + std::string("cost.") + std::string(kind) + "." + f);
  }
  return out;
}

// What two stepping cursors can be asked: how far each is, its work and its counters so far.
std::vector<std::string> stepping_quantities() {
  std::vector<std::string> out;
  for (const char* side : {"left.step.", "right.step."}) {
    for (const char* k : {"outer", "outer_total", "work", "covered"}) out.push_back(side + std::string(k));
    for (const std::string& k : kCounters) out.push_back(side + std::string("counters.") + k);
  }
  return out;
}
}  // namespace

std::vector<std::string> callout_quantities(bool stepping) {
  return stepping ? stepping_quantities() : render_quantities();
}

std::string callout_problem(const std::string& path, const viewer::LessonStep& s) {
  if (s.tab == "lab") {
    return path.starts_with("lab.") && path.size() > 4 ? ""
                                                       : "a number of the lab page, \"lab.NAME\" (NAME as the page "
                                                         "shows it, e.g. \"lab.textbook error (ulps)\")";
  }
  if (s.tab != "compare") return "no call-out on the playground (its pages record no numbers)";
  const bool stepping = s.step_outer >= 0;
  const std::vector<std::string> names = callout_quantities(stepping);
  if (std::find(names.begin(), names.end(), path) != names.end()) {
    const bool cost_shown = s.show_left == "cost" || s.show_right == "cost" || s.structure_depth >= 0;
    if (path.find(".cost.") != std::string::npos && !cost_shown)
      return "a cost quantity with a cost view (\"show_left\" or \"show_right\": \"cost\"), which makes the viewer "
             "record the cost maps";
    return "";
  }
  if (stepping)
    return "while stepping, a cursor's quantity: left.step.work, left.step.outer, left.step.covered, "
           "left.step.counters.NAME (or right.step....)";
  return "a quantity of rastray compare's summary.json: diff.coverage_mismatch, diff.prim_mismatch, "
         "diff.referee.left_right, mismatch_classes.CLASS, left.cost.KIND.max, ... (docs/lessons.md)";
}

}  // namespace rastray::cli
