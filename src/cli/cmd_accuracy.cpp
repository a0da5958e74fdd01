// rastray accuracy: every variant of the two loops against a reference, error against run time.
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/accuracy/metrics.h"
#include "cli/accuracy/plot.h"
#include "cli/accuracy/variants.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/option_checks.h"
#include "cli/gnuplot.h"
#include "cli/output_dir.h"
#include "common/image/image_io.h"
#include "common/util/output_set.h"

namespace rastray::cli {

namespace {
struct AccuracyArgs {
  std::string scene, out = "out/accuracy", size = "320x240";
  bool naive = false, json = false;
  int threads = 2;
};

// RMS colour error in 8-bit steps from a PSNR in dB: psnr = 20 log10(255 / rms).
double rms_from_psnr(double psnr) { return std::isfinite(psnr) ? 255.0 * std::pow(10.0, -psnr / 20.0) : 0.0; }

int run_accuracy(AccuracyArgs& a) {
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.size, load_s);
  refuse_folder_onto_input("--out", a.out, {"accuracy.json", "accuracy.csv", "accuracy.png", "accuracy_tolerance.png"},
                           scene.input_files);
  check_output_dir(a.out);
  const std::filesystem::path out(a.out);
  RenderOptions base;
  base.threads = a.threads;
  const double pixels = double(scene.camera.width) * scene.camera.height;

  // References: the robust raycaster at pixel centres (visibility, depth) and at 64 samples (colour).
  progress("reference: raytrace watertight double, 1 and 64 samples per pixel");
  RenderRun exact = render_with("raytrace", scene, base);
  RenderOptions many = base;
  many.samples_per_pixel = 64;
  RenderRun colour = render_with("raytrace", scene, many);

  std::vector<Variant> variants = accuracy_variants(base, a.naive);
  nlohmann::json rows = nlohmann::json::array();
  std::vector<PlotPoint> points;
  std::string csv = "label,renderer,time_s,coverage_mismatch,prim_mismatch,depth_rel_mean,depth_rel_max,depth_ulps_mean,"
                    "depth_ulps_max,psnr,shadow_darker,shadow_brighter\n";
  std::printf("%-20s %9s %9s %9s %10s %10s %8s %8s %8s\n", "variant", "time ms", "coverage", "prim", "depth rel",
              "ulps max", "PSNR dB", "darker", "brighter");
  for (const Variant& v : variants) {
    progress("variant: " + v.label);
    // The fastest of several runs: the first pays for cold caches and page faults, and on a shared machine
    // any one run can lose a slice to another process. At least two, up to five while they take under half
    // a second in all (the naive loops run once).
    RenderRun run = render_with(v.renderer, scene, v.options);
    if (v.renderer.find("naive") == std::string::npos) {
      double spent = run.time_s;
      for (int runs = 1; runs < 2 || (runs < 5 && spent < 0.5); ++runs) {
        RenderRun again = render_with(v.renderer, scene, v.options);
        spent += again.time_s;
        if (again.time_s < run.time_s) run = std::move(again);
      }
    }
    AccuracyMetrics m = measure(run.frame, exact.frame, colour.frame);
    nlohmann::json row = to_json(m);
    if (v.options.samples_per_pixel > 1) {
      // Shadow disagreement is judged against the one-sample reference: anti-aliased edges would count.
      row["shadow_darker"] = nullptr;
      row["shadow_brighter"] = nullptr;
      m.shadow_darker = m.shadow_brighter = 0;
    }
    row["label"] = v.label;
    row["renderer"] = v.renderer;
    row["time_s"] = run.time_s;
    rows.push_back(row);
    points.push_back({v.label, run.time_s * 1e3, rms_from_psnr(m.psnr), double(m.coverage_mismatch + m.prim_mismatch) / pixels});
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%.6f,%llu,%llu,%.4g,%.4g,%.4g,%.4g,%.3f,%llu,%llu\n", v.label.c_str(),
                  v.renderer.c_str(), run.time_s, (unsigned long long)m.coverage_mismatch, (unsigned long long)m.prim_mismatch,
                  m.depth_rel_mean, m.depth_rel_max, m.depth_ulps_mean, m.depth_ulps_max, m.psnr,
                  (unsigned long long)m.shadow_darker, (unsigned long long)m.shadow_brighter);
    csv += line;
    std::printf("%-20s %9.1f %9llu %9llu %10.2e %10.3g %8.2f %8llu %8llu\n", v.label.c_str(), run.time_s * 1e3,
                (unsigned long long)m.coverage_mismatch, (unsigned long long)m.prim_mismatch, m.depth_rel_mean,
                m.depth_ulps_max, m.psnr, (unsigned long long)m.shadow_darker, (unsigned long long)m.shadow_brighter);
  }

  // The tolerance sweep: the raycaster's fixed epsilon and the rasterizer's bias, from far too small to far too large.
  std::vector<SweepPoint> eps_points, bias_points;
  nlohmann::json sweep = {{"epsilon", nlohmann::json::array()}, {"bias", nlohmann::json::array()}};
  for (double eps : {0.0, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1}) {
    RenderOptions o = base;
    o.shadow_epsilon = eps;
    o.shadow_epsilon_scaled = false;
    AccuracyMetrics m = measure(render_with("raytrace", scene, o).frame, exact.frame, colour.frame);
    eps_points.push_back({eps, double(m.shadow_darker), double(m.shadow_brighter)});
    sweep["epsilon"].push_back({{"epsilon", eps}, {"darker", m.shadow_darker}, {"brighter", m.shadow_brighter}});
  }
  for (double bias : {0.0, 1e-5, 1e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1}) {
    RenderOptions o = base;
    o.shadow_bias = bias;
    AccuracyMetrics m = measure(render_with("raster", scene, o).frame, exact.frame, colour.frame);
    bias_points.push_back({bias, double(m.shadow_darker), double(m.shadow_brighter)});
    sweep["bias"].push_back({{"bias", bias}, {"darker", m.shadow_darker}, {"brighter", m.shadow_brighter}});
  }

  nlohmann::json report = {
      {"scene", a.scene.empty() ? std::string("default") : a.scene},
      {"width", scene.camera.width},
      {"height", scene.camera.height},
      {"threads", a.threads},
      {"reference", {{"visibility", "raytrace, watertight, double, pixel centres"},
                     {"colour", "raytrace, watertight, double, 64 samples per pixel"},
                     {"time_s", exact.time_s + colour.time_s}}},
      {"variants", rows},
      {"tolerance_sweep", sweep},
  };
  // The report, the table and the plots as one result set: all new, or (a failure, Ctrl-C) all as they were.
  OutputSet set(out / ".rastray-accuracy.files");
  set.create_folder(out);
  set.add(out / "accuracy.json", report.dump(2) + "\n");
  set.add(out / "accuracy.csv", csv);
  bool plots = gnuplot_available();
  if (plots) {
    plot_accuracy(set, out / "accuracy.png", points, "rastray accuracy: " + report["scene"].get<std::string>() + " at " + a.size);
    plot_sweep(set, out / "accuracy_tolerance.png", eps_points, bias_points);
  }
  set.commit();
  if (a.json) print_json(report);
  std::printf("wrote %s/accuracy.json, accuracy.csv%s\n", a.out.c_str(), plots ? ", accuracy.png, accuracy_tolerance.png" : "");
  if (!plots) std::fprintf(stderr, "warning: no plots: gnuplot not found (apt-get install gnuplot-nox)\n");
  return 0;
}
}  // namespace

Command add_accuracy(CLI::App& app) {
  auto args = std::make_shared<AccuracyArgs>();
  CLI::App* sub = app.add_subcommand("accuracy", "every variant against a reference: error against run time, plots");
  sub->add_option("scene", args->scene, "scene .json or bare .obj (default: the built-in scene)");
  sub->add_option("--out", args->out, "output folder (default: out/accuracy)");
  sub->add_option("--size", args->size, "image size (default 320x240)");
  sub->add_option("--threads", args->threads, "worker threads (default 2; 0: all cores)")->check(integer_in(0, kMaxThreads));
  sub->add_flag("--naive", args->naive, "also run the two naive loops (slow)");
  sub->add_flag("--json", args->json, "print the report as JSON");
  return [sub, args] { return sub->parsed() ? run_accuracy(*args) : -1; };
}

}  // namespace rastray::cli
