// rastray grade: a student's own loop judged pixel by pixel against the exact answer, each wrong pixel
// explained by the classic mistake that reproduces it (docs/grading.md). Exit 0 pass, 1 fail, 2 bad input.
#include <iostream>
#include <memory>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/grade/grade_folder.h"
#include "cli/output_dir.h"
#include "common/util/errors.h"

namespace rastray::cli {

namespace {

struct GradeArgs {
  std::string scene, dir, out, loop = "any";
  int colour_tolerance = 2;
  int threads = 0;
  MemoryBudget memory{};
};

grade::LoopKind loop_kind(const std::string& text) {
  if (text == "any") return grade::LoopKind::Any;
  if (text == "raster") return grade::LoopKind::Raster;
  if (text == "raytrace") return grade::LoopKind::Raytrace;
  throw InputError("--loop " + text + ": expected any, raster or raytrace");
}

int run_grade(const GradeArgs& a) {
  grade::GradeSettings settings;
  settings.loop = loop_kind(a.loop);
  settings.tolerances.colour = a.colour_tolerance;
  settings.threads = a.threads;
  settings.memory = a.memory;
  const std::filesystem::path dir(a.dir), out = a.out.empty() ? dir / "grade" : std::filesystem::path(a.out);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(a.dir + ": expected the student's output folder");
  check_output_dir(out);
  double load_s = 0;
  const Scene scene = load_scene_for(a.scene, "", load_s, a.memory);
  grade::GradeSummary s = grade::grade_folder(scene, a.scene, dir, out, settings);
  std::cout << s.line << "\nwrote " << (out / "report.txt").string() << ", cause_map.png, grade.json, results.json\n";
  return s.passed ? 0 : 1;
}

}  // namespace

Command add_grade(CLI::App& app) {
  auto args = std::make_shared<GradeArgs>();
  CLI::App* sub = app.add_subcommand("grade", "grade a student's image against the exact answer, naming each mistake");
  sub->add_option("scene", args->scene, "the scene the student rendered (its `rastray export`)")->required();
  sub->add_option("dir", args->dir,
                  "the student's output folder: image.png, optional prim.png|prim.pfm, depth.pfm, "
                  "shadow.png, trace.jsonl");
  sub->add_option("--out", args->out, "result folder (default DIR/grade)");
  sub->add_option("--loop", args->loop, "the student's loop: raster, raytrace or any (which mistakes to try)");
  sub->add_option("--colour-tolerance", args->colour_tolerance, "sRGB levels per channel a right pixel may be off (2)")
      ->check(CLI::Range(0, 255));
  sub->add_option("--threads", args->threads, "worker threads (0: all cores)")->check(CLI::Range(0, 256));
  add_memory_budget_option(*sub, args->memory);
  return [sub, args] { return sub->parsed() ? run_grade(*args) : -1; };
}

}  // namespace rastray::cli
