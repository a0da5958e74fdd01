// rastray bench: our loops beside Embree and Mesa, in one process, on the same scenes, camera, size and
// threads; a table, JSON and CSV, and with --scaling the log-log plots of time against triangles and pixels.
#include <malloc.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "cli/bench/accel_sweep.h"
#include "cli/bench/generated.h"
#include "cli/bench/report.h"
#include "cli/bench/scaling.h"
#include "cli/bench/suite.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/option_checks.h"
#include "cli/output_dir.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "common/util/parallel.h"

namespace rastray::cli {

namespace {
struct BenchArgs {
  std::vector<std::string> scenes, loops;
  std::string out;
  bool json = false, scaling = false, no_naive = false, accel_sweep = false;
  int runs = 5, warmup = 1;
  double naive_budget = 2e7;
  CommonOptions common;
};

// The files bench writes into its --out folder (the scaling ones with --scaling).
const std::vector<std::string> kBenchFiles = {"bench.json",      "bench.csv",      "scaling.dat",
                                              "scaling.gp",      "scaling.csv",    "scaling.png",
                                              "accel_sweep.dat", "accel_sweep.gp", "accel_sweep.csv",
                                              "accel_sweep.png"};

int run_bench(BenchArgs& a) {
  if (a.common.size.empty()) a.common.size = "1024x1024";
  resolve_common_options(a.common);
  auto [width, height] = parse_size(a.common.size);
  for (const std::string& loop : a.loops) {
    static const std::vector<std::string> known = {
        "build",  "primary",  "primary-scalar", "primary-packets", "primary-packets16", "shadow",
        "raster", "raytrace", "raster-primary", "raster-naive",   "raytrace-naive"};
    if (std::find(known.begin(), known.end(), loop) == known.end())
      throw InputError(
          "--loops " + loop +
          ": expected build, primary, primary-scalar, primary-packets, primary-packets16, shadow, raster, raytrace, "
          "raster-primary, raster-naive or raytrace-naive");
  }
  // --out is made only once every argument and scene has been checked, just before the first write.
  if (!a.out.empty()) check_output_dir(a.out);
  const int threads = resolve_threads(a.common.render.threads);
  // Steady state: every frame allocates its buffers anew, and glibc would hand large ones back to the kernel
  // and fault them in again, page by page, on the next frame (tens of ms a frame on this project's VMs). A
  // renderer running frame after frame keeps them: so does the bench process, by keeping freed memory.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  // llvmpipe reads its thread count once, when the first GL context is made: set it before any.
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);

  bench::SuiteOptions options;
  options.render = a.common.render;
  options.render.threads = threads;
  options.runs = a.runs;
  options.warmup = a.warmup;
  options.naive_budget = a.no_naive ? 0 : a.naive_budget;
  options.loops = a.loops;

  nlohmann::json all = nlohmann::json::array();
  std::string csv = bench::csv_header();
  const bool sweeps = a.scaling || a.accel_sweep;
  if (a.scenes.empty() && !sweeps) a.scenes.push_back("");
  const std::string folder = a.out.empty() && sweeps ? "out/bench" : a.out;  // where the sweeps write without --out
  refuse_folder_onto_input(a.out.empty() ? "--scaling" : "--out", folder, kBenchFiles, a.scenes);
  std::vector<std::string> inputs = a.scenes;  // and every scene's files, for the result set
  for (std::string name : a.scenes) {
    if (name == "default") name.clear();  // the built-in scene by name, beside others in one run
    std::optional<Scene> generated = bench::generated_scene(name, width, height);
    double load_s = 0;
    Scene scene =
        generated ? std::move(*generated) : load_scene_for(name, a.common.size, load_s, a.common.render.memory);
    refuse_folder_onto_input(a.out.empty() ? "--scaling" : "--out", folder, kBenchFiles, scene.input_files);
    inputs.insert(inputs.end(), scene.input_files.begin(), scene.input_files.end());
    std::string label = name.empty() ? "default scene" : name;
    bench::SceneBench b = bench::bench_scene(label, scene, options);
    if (!a.json) {
      bench::print_table(std::cout, b);
      std::cout << "\n";
    }
    all.push_back(bench::bench_json(b));
    csv += bench::csv_rows(b);
  }
  nlohmann::json j = {{"threads", threads}, {"scenes", all}, {"cores", resolve_threads(0)}};
  bench::ScalingOptions scaling;
  scaling.suite = options;
  bench::Scaling scaled;
  if (a.scaling) scaled = bench::run_scaling(scaling);
  bench::AccelSweepOptions sweep_options;
  sweep_options.suite = options;
  bench::AccelSweep sweep;
  if (a.accel_sweep) sweep = bench::run_accel_sweep(sweep_options);
  // What goes to files is one result set, made once the measuring is over: all new, or (a failure, a full
  // disk, Ctrl-C) all as it was. --scaling without --out writes its files into out/bench.
  std::filesystem::path out(folder);
  if (!out.empty()) {
    OutputSet set(inputs, {out / ".rastray-bench.files", [](const std::string& name) {
                             return std::find(kBenchFiles.begin(), kBenchFiles.end(), name) != kBenchFiles.end();
                           }});
    if (a.out.empty()) set.create_folder(out.parent_path());
    set.create_folder(out);
    if (a.scaling) {
      bench::add_scaling_files(set, out, scaling, scaled);  // sets scaled.plot, which bench.json reports
      j["scaling"] = bench::scaling_json(scaled);
    }
    if (a.accel_sweep) {
      bench::add_accel_sweep_files(set, out, sweep);
      j["accel_sweep"] = bench::accel_sweep_json(sweep);
    }
    if (!a.out.empty()) {
      set.add(out / "bench.json", j.dump(2) + "\n");
      set.add(out / "bench.csv", csv);
    }
    set.commit();
  }
  if (a.scaling && !a.json) bench::print_scaling(std::cout, scaled);
  if (a.accel_sweep && !a.json) bench::print_accel_sweep(std::cout, sweep);
  if (!a.out.empty() && !a.json)
    std::cout << "wrote " << (out / "bench.json").string() << " and " << (out / "bench.csv").string() << "\n";
  if (a.json) print_json(j);
  return 0;
}
}  // namespace

Command add_bench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench", "time our loops beside Embree and Mesa (llvmpipe) on the same scenes");
  sub->add_option("scenes", args->scenes,
                  "scenes (.json, a mesh file, generated: sphere:N, soup:N, stadium:N, unequal:N, or default: the built-in scene, which is also what no scene means)");
  sub->add_option("--out", args->out, "folder for bench.json, bench.csv (and the sweeps' plots and data)");
  sub->add_flag("--json", args->json, "print the results as JSON instead of tables");
  sub->add_flag("--scaling", args->scaling,
                "also time generated meshes of 1e2..1e6 triangles and 256^2..2048^2 pixels");
  sub->add_flag("--accel-sweep", args->accel_sweep,
                "also time every rung of both ladders (--accel, --raster-traversal) on spheres of 1e2..1e6 "
                "triangles, the built-in scene, a real mesh and the classic failure cases: accel_sweep.png/.csv");
  sub->add_option("--runs", args->runs, "timed runs per measurement (median, min and max shown; default 5)")
      ->check(integer_in(1, 1000));
  sub->add_option("--warmup", args->warmup, "untimed runs before them (default 1)")->check(integer_in(0, 100));
  sub->add_option("--naive-budget", args->naive_budget, "naive loops: largest triangles x pixels (default 2e7)")
      ->check(number_at_least(0));
  sub->add_flag("--no-naive", args->no_naive, "skip the naive loops");
  sub->add_option("--loops", args->loops,
                  "only these rows: build primary primary-scalar primary-packets primary-packets16 shadow raster "
                  "raytrace raster-primary raster-naive raytrace-naive")
      ->delimiter(',');
  add_common_options(*sub, args->common);
  return [sub, args] { return sub->parsed() ? run_bench(*args) : -1; };
}

}  // namespace rastray::cli
