#include "cli/grade/grade_folder.h"

#include <cstdio>

#include "cli/grade/grade_outputs.h"
#include "cli/grade/student_outputs.h"
#include "cli/grade/trace_lockstep.h"
#include "cli/grade/truth.h"
#include "common/image/png_file.h"
#include "common/util/output_set.h"

namespace rastray::cli::grade {

namespace {

std::string summary_line(const std::string& dir, const Attribution& a, const Score& s) {
  char b[512];
  const Hypothesis* main = a.main_cause();
  std::string cause = main ? std::string(main->title) + " (" + std::to_string(a.causes.front().assigned) + " px)"
                           : std::string(a.wrong ? "none found" : "-");
  std::snprintf(b, sizeof b, "%s: %s, %llu of %llu pixels wrong, main cause: %s, unexplained %llu, score %.2f",
                dir.c_str(), s.passed ? "pass" : "fail", (unsigned long long)a.wrong, (unsigned long long)a.pixels,
                cause.c_str(), (unsigned long long)a.unexplained, s.total());
  return b;
}

// The result folder's manifest: a later grade into the same folder removes what this one wrote and it does not
// (a failed run's folder keeps no cause map of an earlier success), and nothing else.
SetManifest result_manifest(const std::filesystem::path& out) {
  return {out / ".rastray-grade.files", [](const std::string& name) {
            return name == "cause_map.png" || name == "report.txt" || name == "grade.json" || name == "results.json";
          }};
}

}  // namespace

RenderOptions grading_options(const GradeSettings& settings) {
  RenderOptions o;
  o.texture_filter = TextureFilter::Nearest;
  o.threads = settings.threads;
  o.memory = settings.memory;
  return o;
}

GradeSummary grade_folder(const Scene& scene, const std::string& scene_name, const std::filesystem::path& dir,
                          const std::filesystem::path& out, const GradeSettings& settings, const std::string& label) {
  const Camera& c = scene.camera;
  StudentOutputs student = read_student_outputs(dir, c.width, c.height, uint32_t(scene.primitive_count()));
  if (!settings.left_trace.empty()) {
    student.trace = read_trace(settings.left_trace, size_t(1) << 24);
    student.has_trace = true;
    student.files.push_back(settings.left_trace);
  }
  const RenderOptions options = grading_options(settings);
  std::optional<Lockstep> lockstep;
  if (student.has_trace) lockstep = step_in_lockstep(scene, options, settings.loop, student.trace);
  const Truth truth = exact_truth(scene, options);
  const std::vector<HypothesisFrames> hyps = render_hypotheses(scene, options, truth, settings.loop);
  const Attribution a = attribute(student, truth, hyps, settings.tolerances);
  const GradeContext g{scene_name, label, truth, student, a, settings.tolerances, lockstep ? &*lockstep : nullptr};
  const Score s = score_of(g);
  OutputSet set(student.files, result_manifest(out));
  set.create_folder(out);
  set.add(out / "cause_map.png", png_bytes(cause_map(g)));
  set.add(out / "report.txt", report_text(g));
  set.add(out / "grade.json", grade_json(g).dump(1) + "\n");
  set.add(out / "results.json", gradescope_json(g).dump(1) + "\n");
  set.commit();
  GradeSummary sum{a.pixels, a.wrong, a.unexplained, "", 0, s.total(), s.passed, summary_line(label, a, s)};
  if (const Hypothesis* m = a.main_cause()) sum.main_cause = m->key, sum.main_pixels = a.causes.front().assigned;
  return sum;
}

GradeSummary write_failed_grade(const std::string& scene_name, const std::string& label,
                                const std::filesystem::path& out, const std::string& reason) {
  const std::string report = "rastray grade: " + label + " against " + scene_name +
                             "\n\nNo gradable output: " + reason + "\nScore: 0 of 100 (not yet).\n";
  nlohmann::json grade = {{"scene", scene_name}, {"dir", label}, {"failed", reason}, {"score", 0}, {"passed", false}};
  nlohmann::json results = {
      {"score", 0},
      {"output", report},
      {"visibility", "visible"},
      {"tests", {{{"name", "program ran and wrote image.png"}, {"score", 0}, {"max_score", 100}, {"output", reason}}}}};
  OutputSet set({}, result_manifest(out));
  set.create_folder(out);
  set.add(out / "report.txt", report);
  set.add(out / "grade.json", grade.dump(1) + "\n");
  set.add(out / "results.json", results.dump(1) + "\n");
  set.commit();
  GradeSummary sum;
  sum.line = label + ": fail, " + reason;
  return sum;
}

}  // namespace rastray::cli::grade
