// gnuplot plots for `rastray accuracy`: error against run time with the Pareto front, and the
// shadow-tolerance sweep, drawn into the command's result set (cli/gnuplot.h).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/util/output_set.h"

namespace rastray::cli {

struct PlotPoint {
  std::string label;
  double time_ms, colour_error, geometry_error;
};
struct SweepPoint {
  double tolerance;
  double darker, brighter;
};

// Lowest error for its time: a point is on the front when no faster point has a lower error.
std::vector<size_t> pareto_front(const std::vector<PlotPoint>& points, bool colour);

// Both need gnuplot (gnuplot_available()); they throw when it fails (plot_into).
void plot_accuracy(OutputSet& set, const std::filesystem::path& png, const std::vector<PlotPoint>& points,
                   const std::string& title);
void plot_sweep(OutputSet& set, const std::filesystem::path& png, const std::vector<SweepPoint>& epsilon,
                const std::vector<SweepPoint>& bias);

}  // namespace rastray::cli
