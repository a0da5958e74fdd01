// gnuplot plots for `rastray accuracy`: error against run time with the Pareto front, and the
// shadow-tolerance sweep. Written through a temporary file and renamed, like every output.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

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

bool gnuplot_available();
// Returns false (and says why in `why`) when gnuplot is missing or fails.
bool plot_accuracy(const std::filesystem::path& png, const std::vector<PlotPoint>& points, const std::string& title,
                   std::string& why);
bool plot_sweep(const std::filesystem::path& png, const std::vector<SweepPoint>& epsilon,
                const std::vector<SweepPoint>& bias, std::string& why);

}  // namespace rastray::cli
