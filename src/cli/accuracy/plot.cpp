#include "cli/accuracy/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <unistd.h>

namespace rastray::cli {

namespace {
constexpr double kFloor = 1e-7;  // zero errors are drawn on this floor of the log axis

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? '\'' : c;
  return q + "\"";
}

bool run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& tmp, const std::filesystem::path& png,
                 std::string& why) {
  std::string cmd = "gnuplot " + quote(script.string()) + " 2>" + quote(script.string() + ".log");
  if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(tmp)) {
    why = "gnuplot failed, see " + script.string() + ".log";
    return false;
  }
  std::filesystem::rename(tmp, png);
  std::filesystem::remove(script);
  std::filesystem::remove(script.string() + ".log");
  return true;
}
}  // namespace

std::vector<size_t> pareto_front(const std::vector<PlotPoint>& points, bool colour) {
  std::vector<size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  auto err = [&](size_t i) { return colour ? points[i].colour_error : points[i].geometry_error; };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return points[a].time_ms < points[b].time_ms || (points[a].time_ms == points[b].time_ms && err(a) < err(b));
  });
  std::vector<size_t> front;
  double best = INFINITY;
  for (size_t i : order) {
    if (err(i) < best) {
      front.push_back(i);
      best = err(i);
    }
  }
  return front;
}

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool plot_accuracy(const std::filesystem::path& png, const std::vector<PlotPoint>& points, const std::string& title,
                   std::string& why) {
  if (!gnuplot_available()) {
    why = "gnuplot not found (apt-get install gnuplot-nox)";
    return false;
  }
  auto dir = png.parent_path();
  auto script = dir / ".accuracy.gp", tmp = dir / ".accuracy.png.tmp";
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1600,700 font 'Sans,10'\nset output " << quote(tmp.string()) << "\n";
  gp << "set multiplot layout 1,2 title " << quote(title) << " font 'Sans,13'\n";
  gp << "set logscale xy\nset grid\nset key top right\nset xlabel 'run time (ms, 2 threads)'\n";
  for (int panel = 0; panel < 2; ++panel) {
    bool colour = panel == 0;
    gp << "set ylabel " << quote(colour ? "colour RMS error vs 64-spp reference (8-bit steps)"
                                        : "coverage + primitive mismatches (fraction of pixels)")
       << "\nset title " << quote(colour ? "colour error against time" : "visibility error against time") << "\n";
    gp << "$points" << panel << " << EOD\n";
    for (const PlotPoint& p : points)
      gp << p.time_ms << " " << std::max(kFloor, colour ? p.colour_error : p.geometry_error) << " " << quote(p.label) << "\n";
    gp << "EOD\n$front" << panel << " << EOD\n";
    for (size_t i : pareto_front(points, colour))
      gp << points[i].time_ms << " " << std::max(kFloor, colour ? points[i].colour_error : points[i].geometry_error) << "\n";
    gp << "EOD\n";
    gp << "plot $front" << panel << " using 1:2 with lines lw 2 lc rgb '#d62728' title 'Pareto front', "
       << "$points" << panel << " using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' title 'variant', "
       << "$points" << panel << " using 1:2:3 with labels offset 0.6,0.5 left font 'Sans,8' rotate by 20 notitle\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return run_gnuplot(script, tmp, png, why);
}

bool plot_sweep(const std::filesystem::path& png, const std::vector<SweepPoint>& epsilon, const std::vector<SweepPoint>& bias,
                std::string& why) {
  if (!gnuplot_available()) {
    why = "gnuplot not found (apt-get install gnuplot-nox)";
    return false;
  }
  auto dir = png.parent_path();
  auto script = dir / ".tolerance.gp", tmp = dir / ".tolerance.png.tmp";
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1400,560 font 'Sans,10'\nset output " << quote(tmp.string()) << "\n";
  gp << "set multiplot layout 1,2 title 'shadow tolerance: too small gives acne (darker), too large detaches shadows (brighter)' font 'Sans,12'\n";
  gp << "set logscale x\nset logscale y\nset grid\nset ylabel 'pixels (+1)'\nset key top center\n";
  for (int panel = 0; panel < 2; ++panel) {
    const auto& pts = panel == 0 ? epsilon : bias;
    gp << "set xlabel " << quote(panel == 0 ? "raycaster shadow-ray epsilon (world units, fixed)" : "rasterizer shadow-map bias (relative)")
       << "\nset title " << quote(panel == 0 ? "raytrace: shadow-ray epsilon" : "raster: shadow-map depth bias") << "\n";
    gp << "$s" << panel << " << EOD\n";
    for (const SweepPoint& p : pts) gp << std::max(p.tolerance, 1e-9) << " " << p.darker + 1 << " " << p.brighter + 1 << "\n";
    gp << "EOD\nplot $s" << panel << " using 1:2 with linespoints lw 2 pt 7 title 'darker than reference (acne)', "
       << "$s" << panel << " using 1:3 with linespoints lw 2 pt 5 title 'brighter than reference (leak / detached)'\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return run_gnuplot(script, tmp, png, why);
}

}  // namespace rastray::cli
