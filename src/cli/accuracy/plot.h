// gnuplot plots for `rastray accuracy`: error against run time with the Pareto front, and the
// shadow-tolerance sweep, drawn into the command's result set (cli/gnuplot.h).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "cli/accuracy/pareto.h"
#include "cli/accuracy/timing.h"
#include "common/util/output_set.h"

namespace rastray::cli {

struct SweepPoint {
  double tolerance;
  double darker, brighter;
};

// What the two panels of the error-against-time plot show: the left one colour_error, the right one
// geometry_error (the defaults: `rastray accuracy`'s).
struct PlotAxes {
  std::string left_title = "colour error against time";
  std::string left_label = "colour RMS error vs 64-spp reference (8-bit steps)";
  std::string right_title = "visibility error against time";
  std::string right_label = "coverage + primitive mismatches (fraction of pixels; 1e-7: none)";
  std::string time_label;  // says how many threads the runs had: run_time_label()
  std::string raster_key = "rasterizer variant", raycaster_key = "raycaster variant";
  double left_floor = 1e-7, right_floor = 1e-7;  // zero errors are drawn on this floor of the log axis
};

// Both need gnuplot (gnuplot_available()); they throw when it fails (plot_into).
void plot_accuracy(OutputSet& set, const std::filesystem::path& png, const std::vector<PlotPoint>& points,
                   const std::string& title, const PlotAxes& axes);
void plot_sweep(OutputSet& set, const std::filesystem::path& png, const std::vector<SweepPoint>& epsilon,
                const std::vector<SweepPoint>& bias);

}  // namespace rastray::cli
