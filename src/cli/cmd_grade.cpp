// rastray grade: a student's own loop judged pixel by pixel against the exact answer, each wrong pixel
// explained by the classic mistake that reproduces it (docs/grading.md). One student's folder, one program run
// with --run, a course's submissions with --submissions (in parallel processes, --shard K/N), or --merge.
// Exit 0 pass, 1 fail (a wrong pixel, or a --run program that crashed, hung or wrote nothing gradable),
// 2 bad input.
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/grade/batch.h"
#include "cli/grade/grade_folder.h"
#include "cli/grade/scene_export.h"
#include "cli/grade/student_run.h"
#include "cli/output_dir.h"
#include "common/util/errors.h"
#include "common/util/memory_budget.h"

namespace rastray::cli {

namespace {

struct GradeArgs {
  std::string scene, dir, out, loop = "any", run, shard, merge, left_trace;
  std::vector<std::string> submissions;
  int colour_tolerance = 2;
  int threads = 0, jobs = 0;
  int time_limit = 60;
  std::string memory_limit = "2G";
  MemoryBudget memory{};
};

grade::LoopKind loop_kind(const std::string& text) {
  if (text == "any") return grade::LoopKind::Any;
  if (text == "raster") return grade::LoopKind::Raster;
  if (text == "raytrace") return grade::LoopKind::Raytrace;
  throw InputError("--loop " + text + ": expected any, raster or raytrace");
}

// A fresh folder under $TMPDIR (else /tmp) for the export and the program's outputs, removed afterwards.
struct WorkFolder {
  std::filesystem::path path;
  WorkFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/rastray-grade-XXXXXX";
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch folder " + pattern);
    path = pattern;
  }
  ~WorkFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

grade::StudentLimits student_limits(const GradeArgs& a) {
  grade::StudentLimits limits;
  limits.child.wall_seconds = limits.child.cpu_seconds = a.time_limit;
  limits.child.memory_bytes = parse_memory_budget(a.memory_limit, "--memory-limit").bytes();
  if (limits.child.memory_bytes == 0)
    throw InputError("--memory-limit " + a.memory_limit + ": expected a size, e.g. 2G");
  return limits;
}

// The student's program run on the export, then graded; its failures are the student's: exit 1, score 0.
int run_and_grade(const GradeArgs& a, const Scene& scene, const grade::GradeSettings& settings,
                  const std::filesystem::path& out) {
  const grade::StudentLimits limits = student_limits(a);
  const std::string label = a.dir.empty() ? a.run : a.dir;
  WorkFolder work;
  const std::filesystem::path exported = work.path / "scene", written = work.path / "out";
  grade::write_export(scene, exported, scene.input_files);
  std::filesystem::create_directory(written);
  const auto command = grade::student_command(a.run, exported, written, a.dir.empty() ? "." : a.dir);
  std::optional<std::string> failure = grade::run_student(command, limits);
  if (!failure) {
    try {
      grade::GradeSummary s = grade::grade_folder(scene, a.scene, written, out, settings, label);
      std::cout << s.line << "\n";
      return s.passed ? 0 : 1;
    } catch (const InputError& e) {
      failure = "wrote outputs that cannot be graded: " + one_line(e.what());
      const std::string prefix = written.string() + "/";  // the scratch folder is gone afterwards: name the file
      for (size_t at = failure->find(prefix); at != std::string::npos; at = failure->find(prefix))
        failure->replace(at, prefix.size(), "");
    }
  }
  grade::GradeSummary s = grade::write_failed_grade(a.scene, label, out, "the program " + *failure);
  std::cerr << "rastray: " << label << ": the program " << *failure << "\n";
  std::cout << s.line << "\n";
  return 1;
}

int run_grade(const GradeArgs& a) {
  if (!a.merge.empty()) return grade::merge_results(a.merge);
  if (a.scene.empty()) throw InputError("grade: expected SCENE (or --merge ROOT)");
  grade::GradeSettings settings;
  settings.loop = loop_kind(a.loop);
  settings.tolerances.colour = a.colour_tolerance;
  settings.threads = a.threads;
  settings.memory = a.memory;
  settings.left_trace = a.left_trace;
  if (!a.submissions.empty()) {
    if (a.out.empty()) throw InputError("--submissions: expected --out ROOT for the result folders and the CSV");
    grade::BatchSettings batch{a.scene, a.submissions, a.out, a.run, a.shard, a.jobs, {}};
    for (const std::string& opt :
         {std::string("--loop"), a.loop, std::string("--colour-tolerance"), std::to_string(a.colour_tolerance),
          std::string("--time-limit"), std::to_string(a.time_limit), std::string("--memory-limit"), a.memory_limit})
      batch.pass_on.push_back(opt);
    return grade::grade_batch(batch);
  }
  if (a.dir.empty() && a.run.empty()) throw InputError("grade: expected the student's output folder DIR, or --run");
  const std::filesystem::path dir(a.dir);
  std::error_code ec;
  if (!a.dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw InputError(a.dir + ": expected the student's output folder");
  if (a.out.empty() && a.dir.empty()) throw InputError("--run: expected --out, the result folder");
  const std::filesystem::path out = a.out.empty() ? dir / "grade" : std::filesystem::path(a.out);
  check_output_dir(out);
  double load_s = 0;
  const Scene scene = load_scene_for(a.scene, "", load_s, a.memory);
  if (!a.run.empty()) {
    grade::check_exportable(scene, a.scene);
    return run_and_grade(a, scene, settings, out);
  }
  grade::GradeSummary s = grade::grade_folder(scene, a.scene, dir, out, settings, a.dir);
  std::cout << s.line << "\nwrote " << (out / "report.txt").string() << ", cause_map.png, grade.json, results.json\n";
  return s.passed ? 0 : 1;
}

}  // namespace

Command add_grade(CLI::App& app) {
  auto args = std::make_shared<GradeArgs>();
  CLI::App* sub = app.add_subcommand("grade", "grade a student's image against the exact answer, naming each mistake");
  sub->add_option("scene", args->scene, "the scene the student rendered (its `rastray export`)");
  sub->add_option("dir", args->dir,
                  "the student's output folder: image.png, optional prim.png|prim.pfm, depth.pfm, "
                  "shadow.png, trace.jsonl (with --run: the student's folder, {dir} in CMD)");
  sub->add_option("--out", args->out, "result folder (default DIR/grade); with --submissions the root of them");
  sub->add_option("--run", args->run,
                  "run CMD on the export first, {scene}: the export folder, {out}: where it writes, {dir}: DIR; "
                  "in a sandbox (--time-limit, --memory-limit, a scratch folder)");
  sub->add_option("--time-limit", args->time_limit, "seconds the --run program may take, wall clock and CPU (60)")
      ->check(CLI::Range(1, 86400));
  sub->add_option("--memory-limit", args->memory_limit, "address space of the --run program (2G)");
  sub->add_option("--submissions", args->submissions, "many student folders (DIR/*), graded in parallel processes")
      ->expected(1, -1);
  sub->add_option("--jobs", args->jobs, "processes at once for --submissions (0: one per core)")
      ->check(CLI::Range(0, 256));
  sub->add_option("--shard", args->shard, "K/N: grade only every N-th submission, starting at the K-th (1-based)");
  sub->add_option("--merge", args->merge, "ROOT: rebuild ROOT/grades.csv from every result folder in ROOT");
  sub->add_option("--left-trace", args->left_trace,
                  "the student's trace (JSON lines), stepped in lockstep with rastray's naive loop of its order "
                  "(default DIR/trace.jsonl when there)");
  sub->add_option("--loop", args->loop, "the student's loop: raster, raytrace or any (which mistakes to try)");
  sub->add_option("--colour-tolerance", args->colour_tolerance, "sRGB levels per channel a right pixel may be off (2)")
      ->check(CLI::Range(0, 255));
  sub->add_option("--threads", args->threads, "worker threads (0: all cores)")->check(CLI::Range(0, 256));
  add_memory_budget_option(*sub, args->memory);
  return [sub, args] { return sub->parsed() ? run_grade(*args) : -1; };
}

}  // namespace rastray::cli
