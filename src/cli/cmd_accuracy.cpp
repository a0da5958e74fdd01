// rastray accuracy: every variant of the two loops against a reference, error against run time.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/accuracy/metrics.h"
#include "cli/accuracy/plot.h"
#include "cli/accuracy/roots.h"
#include "cli/accuracy/timing.h"
#include "cli/accuracy/variants.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/gnuplot.h"
#include "cli/input_identity.h"
#include "cli/option_checks.h"
#include "cli/output_dir.h"
#include "common/image/image_io.h"
#include "common/util/output_set.h"

namespace rastray::cli {

namespace {
struct AccuracyArgs {
  std::string scene, out = "out/accuracy", size = "320x240";
  bool naive = false, json = false, roots = false;
  int threads = 2;
  TimingRule timing;  // --rounds sets timing.max_rounds
  MemoryBudget memory;  // --memory-budget
};

// RMS colour error in 8-bit steps from a PSNR in dB: psnr = 20 log10(255 / rms).
double rms_from_psnr(double psnr) { return std::isfinite(psnr) ? 255.0 * std::pow(10.0, -psnr / 20.0) : 0.0; }

// Everything one accuracy run produces, stage by stage: references -> variants -> tolerance sweep -> write -> report.
struct AccuracyResult {
  Scene scene;
  RenderOptions base;
  RenderRun exact, colour;  // the references: visibility and depth, colour
  nlohmann::json rows = nlohmann::json::array();  // a row per variant
  std::vector<PlotPoint> points;
  std::string csv =
      "label,renderer,time_s,time_q1_s,time_q3_s,time_min_s,time_max_s,time_runs,coverage_mismatch,prim_mismatch,depth_rel_mean,depth_rel_max,depth_ulps_mean,"
      "depth_ulps_max,psnr,shadow_darker,shadow_brighter\n";
  std::vector<SweepPoint> eps_points, bias_points;
  nlohmann::json sweep = {{"epsilon", nlohmann::json::array()}, {"bias", nlohmann::json::array()}};
  nlohmann::json report;
  bool plots = false;  // gnuplot was found and drew them
  double timing_s = 0;  // the interleaved timing rounds, in all
};

// Stage 1, the references: the robust raycaster at pixel centres (visibility, depth) and at 64 samples (colour).
void render_references(AccuracyResult& r) {
  progress("reference: raytrace watertight double, 1 and 64 samples per pixel");
  r.exact = render_with("raytrace", r.scene, r.base);
  RenderOptions many = r.base;
  many.samples_per_pixel = 64;
  r.colour = render_with("raytrace", r.scene, many);
}

// One variant's errors against the references, from its first run (which also warms the caches for the timing).
AccuracyMetrics errors_of(const Variant& v, const AccuracyResult& r) {
  AccuracyMetrics m = measure(render_with(v.renderer, r.scene, v.options).frame, r.exact.frame, r.colour.frame);
  // Shadow disagreement is judged against the one-sample reference: anti-aliased edges would count.
  if (v.options.samples_per_pixel > 1) m.shadow_darker = m.shadow_brighter = 0;
  return m;
}

// One variant's JSON row, plot point and CSV line, and its table row printed.
void add_variant(const Variant& v, const AccuracyMetrics& m, const TimeRange& t, AccuracyResult& r) {
  const double pixels = double(r.scene.camera.width) * r.scene.camera.height;
  nlohmann::json row = to_json(m);
  if (v.options.samples_per_pixel > 1) {
    row["shadow_darker"] = nullptr;
    row["shadow_brighter"] = nullptr;
  }
  row["label"] = v.label;
  row["renderer"] = v.renderer;
  row["time_s"] = t.median;
  row["time_range_s"] = to_json(t);
  r.rows.push_back(row);
  r.points.push_back({v.label, t.median * 1e3, rms_from_psnr(m.psnr), double(m.coverage_mismatch + m.prim_mismatch) / pixels,
                      t.q1 * 1e3, t.q3 * 1e3});
  char line[640];
  std::snprintf(line, sizeof line, "%s,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%llu,%llu,%.4g,%.4g,%.4g,%.4g,%.3f,%llu,%llu\n",
                v.label.c_str(), v.renderer.c_str(), t.median, t.q1, t.q3, t.min, t.max, t.runs,
                (unsigned long long)m.coverage_mismatch, (unsigned long long)m.prim_mismatch, m.depth_rel_mean,
                m.depth_rel_max, m.depth_ulps_mean, m.depth_ulps_max, m.psnr, (unsigned long long)m.shadow_darker,
                (unsigned long long)m.shadow_brighter);
  r.csv += line;
  std::printf("%-20s %9.1f %7.1f-%-7.1f %4d %9llu %9llu %10.2e %10.3g %8.2f %8llu %8llu\n", v.label.c_str(),
              t.median * 1e3, t.q1 * 1e3, t.q3 * 1e3, t.runs, (unsigned long long)m.coverage_mismatch,
              (unsigned long long)m.prim_mismatch, m.depth_rel_mean, m.depth_ulps_max, m.psnr,
              (unsigned long long)m.shadow_darker, (unsigned long long)m.shadow_brighter);
}

// Stage 2: every variant's errors, then their times as the median of interleaved rounds (timing.h), the table.
void measure_variants(const AccuracyArgs& a, AccuracyResult& r) {
  const std::vector<Variant> variants = accuracy_variants(r.base, a.naive);
  std::vector<AccuracyMetrics> errors;
  for (const Variant& v : variants) {
    progress("variant: " + v.label);
    errors.push_back(errors_of(v, r));
  }
  progress("timing: " + std::to_string(variants.size()) + " variants in interleaved rounds");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<TimeRange> times = interleaved_times(
      variants.size(), [&](size_t i) { return render_with(variants[i].renderer, r.scene, variants[i].options).time_s; },
      a.timing);
  r.timing_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%-20s %9s %15s %4s %9s %9s %10s %10s %8s %8s %8s\n", "variant", "time ms", "IQR ms", "runs",
              "coverage", "prim", "depth rel", "ulps max", "PSNR dB", "darker", "brighter");
  for (size_t i = 0; i < variants.size(); ++i) add_variant(variants[i], errors[i], times[i], r);
}

// Stage 3, the tolerance sweep: the raycaster's fixed epsilon and the rasterizer's bias, from far too small to
// far too large.
void tolerance_sweep(AccuracyResult& r) {
  for (double eps : {0.0, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1}) {
    RenderOptions o = r.base;
    o.shadow_offset = ShadowOffset::Epsilon;
    o.shadow_epsilon = eps;
    o.shadow_epsilon_scaled = false;
    AccuracyMetrics m = measure(render_with("raytrace", r.scene, o).frame, r.exact.frame, r.colour.frame);
    r.eps_points.push_back({eps, double(m.shadow_darker), double(m.shadow_brighter)});
    r.sweep["epsilon"].push_back({{"epsilon", eps}, {"darker", m.shadow_darker}, {"brighter", m.shadow_brighter}});
  }
  for (double bias : {0.0, 1e-5, 1e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1}) {
    RenderOptions o = r.base;
    o.shadow_bias = bias;
    AccuracyMetrics m = measure(render_with("raster", r.scene, o).frame, r.exact.frame, r.colour.frame);
    r.bias_points.push_back({bias, double(m.shadow_darker), double(m.shadow_brighter)});
    r.sweep["bias"].push_back({{"bias", bias}, {"darker", m.shadow_darker}, {"brighter", m.shadow_brighter}});
  }
}

nlohmann::json report_json(const AccuracyArgs& a, const AccuracyResult& r) {
  return {
      {"scene", a.scene.empty() ? std::string("default") : a.scene},
      {"width", r.scene.camera.width},
      {"height", r.scene.camera.height},
      {"threads", a.threads},
      {"reference",
       {{"visibility", "raytrace, watertight, double, pixel centres"},
        {"colour", "raytrace, watertight, double, 64 samples per pixel"},
        {"time_s", r.exact.time_s + r.colour.time_s}}},
      {"timing",
       {{"rule", timing_rule_words(a.timing)},
        {"time_s", r.timing_s}}},
      {"variants", r.rows},
      {"tolerance_sweep", r.sweep},
  };
}

// Stage 4: the report, the table and the plots as one result set: all new, or (a failure, Ctrl-C) all as they were.
void write_outputs(const AccuracyArgs& a, AccuracyResult& r) {
  const std::filesystem::path out(a.out);
  OutputSet set(r.scene.input_files, {out / ".rastray-accuracy.files", [](const std::string& name) {
                                        return name.rfind("accuracy", 0) ==
                                               0;  // accuracy.json, .csv, .png, _tolerance.png
                                      }});
  set.create_folder(out);
  set.add(out / "accuracy.json", r.report.dump(2) + "\n");
  set.add(out / "accuracy.csv", r.csv);
  r.plots = gnuplot_available();
  if (r.plots) {
    PlotAxes axes;
    axes.time_label = run_time_label(a.threads);  // the threads the variants were timed with
    plot_accuracy(set, out / "accuracy.png", r.points,
                  "rastray accuracy: " + r.report["scene"].get<std::string>() + " at " + a.size, axes);
    plot_sweep(set, out / "accuracy_tolerance.png", r.eps_points, r.bias_points);
  }
  set.commit();
}

// Stage 5: the report on the console (the table came with the variants).
void print_report(const AccuracyArgs& a, const AccuracyResult& r) {
  if (a.json) print_json(r.report);
  std::printf("wrote %s/accuracy.json, accuracy.csv%s\n", a.out.c_str(),
              r.plots ? ", accuracy.png, accuracy_tolerance.png" : "");
  if (!r.plots) std::fprintf(stderr, "warning: no plots: gnuplot not found (apt-get install gnuplot-nox)\n");
}

int run_accuracy(AccuracyArgs& a) {
  if (a.roots) return run_roots({a.scene, a.out, a.size, a.threads, a.json, a.memory});
  AccuracyResult r;
  double load_s = 0;
  r.scene = load_scene_for(a.scene, a.size, load_s, a.memory);
  refuse_folder_onto_input("--out", a.out, {"accuracy.json", "accuracy.csv", "accuracy.png", "accuracy_tolerance.png"},
                           r.scene.input_files);
  check_output_dir(a.out);
  r.base.threads = a.threads;
  r.base.memory = a.memory;
  render_references(r);
  measure_variants(a, r);
  tolerance_sweep(r);
  r.report = report_json(a, r);
  write_outputs(a, r);
  print_report(a, r);
  return 0;
}
}  // namespace

Command add_accuracy(CLI::App& app) {
  auto args = std::make_shared<AccuracyArgs>();
  CLI::App* sub = app.add_subcommand("accuracy", "every variant against a reference: error against run time, plots");
  sub->add_option("scene", args->scene, "scene .json or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb; default: the built-in scene)");
  sub->add_option("--out", args->out, "output folder (default: out/accuracy)");
  sub->add_option("--size", args->size, "image size (default 320x240)");
  sub->add_option("--threads", args->threads, "worker threads (default 2; 0: all cores)")
      ->check(integer_in(0, kMaxThreads));
  add_memory_budget_option(*sub, args->memory);
  sub->add_option("--rounds", args->timing.max_rounds,
                  "timing rounds at most (default 15; 3 to 1000): each variant's time is the median of interleaved runs")
      ->check(integer_in(3, 1000));
  sub->add_flag("--naive", args->naive, "also run the two naive loops (slow)");
  sub->add_flag("--json", args->json, "print the report as JSON");
  sub->add_flag("--roots", args->roots,
                "instead: the torus root finders and the tessellation levels on the scene's analytic shapes, and "
                "the finders on the stiff tori (roots.json, roots.csv, roots.png)");
  return [sub, args] { return sub->parsed() ? run_accuracy(*args) : -1; };
}

}  // namespace rastray::cli
