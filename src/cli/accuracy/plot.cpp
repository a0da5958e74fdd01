#include "cli/accuracy/plot.h"

#include "cli/accuracy/label_layout.h"
#include "cli/gnuplot.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace rastray::cli {

namespace {
std::string quote(const std::string& s) { return gnuplot_quote(s); }
}  // namespace

namespace {
// The accuracy plot's canvas and its panels' plot areas, fixed (in screen fractions), and the axis ranges
// set, so that the label positions computed here land where gnuplot draws the points.
constexpr int kCanvasWidth = 1800, kCanvasHeight = 950;
constexpr double kAreaTop = 0.88, kAreaBottom = 0.075;
constexpr double kAreaLeft[2] = {0.05, 0.55}, kAreaRight[2] = {0.485, 0.985};

// A log axis from a little below the smallest value to a little above the largest (at least a decade):
// the points spread over the whole area, the labels have room.
std::pair<double, double> log_range(double lo, double hi) {
  lo /= 1.5;
  hi = std::max(hi * 1.5, lo * 10);
  return {lo, hi};
}

bool is_raycaster(const std::string& label) { return label.rfind("rt ", 0) == 0 || label.rfind("raytrace", 0) == 0; }
}  // namespace

void plot_accuracy(OutputSet& set, const std::filesystem::path& png, const std::vector<PlotPoint>& points,
                   const std::string& title, const PlotAxes& axes) {
  std::filesystem::path tmp = set.stage_path(png);
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << kCanvasWidth << "," << kCanvasHeight << " font 'Sans,10'\nset output "
     << quote(tmp.string()) << "\n";
  gp << "set multiplot title " << quote(title) << " font 'Sans,13'\n";
  gp << "set logscale xy\nset grid\nset xlabel " << quote(axes.time_label) << "\n";
  gp << "set key horizontal at graph 1, graph 1.035 right font 'Sans,10'\n";
  gp << "set tmargin at screen " << kAreaTop << "\nset bmargin at screen " << kAreaBottom << "\n";
  double t_lo = INFINITY, t_hi = 0;
  for (const PlotPoint& p : points) {
    t_lo = std::min(t_lo, p.lo());
    t_hi = std::max(t_hi, p.hi());
  }
  const auto [x_lo, x_hi] = log_range(t_lo, t_hi);
  // Times with a noise range get it as a horizontal error bar; times alone (the roots plot) plain points.
  const bool ranges = std::any_of(points.begin(), points.end(), [](const PlotPoint& p) { return p.lo() < p.hi(); });
  const std::string style = ranges ? "using 1:2:3:4 with xerrorbars" : "using 1:2 with points";
  for (int panel = 0; panel < 2; ++panel) {
    bool colour = panel == 0;
    const double floor = colour ? axes.left_floor : axes.right_floor;
    auto error = [&](const PlotPoint& p) { return std::max(floor, colour ? p.colour_error : p.geometry_error); };
    double e_lo = INFINITY, e_hi = 0;
    for (const PlotPoint& p : points) {
      e_lo = std::min(e_lo, error(p));
      e_hi = std::max(e_hi, error(p));
    }
    const auto [y_lo, y_hi] = log_range(e_lo, e_hi);
    gp << "set lmargin at screen " << kAreaLeft[panel] << "\nset rmargin at screen " << kAreaRight[panel] << "\n";
    gp << "set xrange [" << x_lo << ":" << x_hi << "]\nset yrange [" << y_lo << ":" << y_hi << "]\n";
    gp << "set format x '%g'\nset format y " << (colour && floor >= 1e-7 ? "'%g'" : "'10^{%L}'") << "\n";
    gp << "set ylabel " << quote(colour ? axes.left_label : axes.right_label) << "\nset title "
       << quote(colour ? axes.left_title : axes.right_title) << " offset 0,1.2\n";
    // Labels: placed in the plot area's pixels, written in graph coordinates (0..1 over the area).
    LabelMetrics m;
    m.width = (kAreaRight[panel] - kAreaLeft[panel]) * kCanvasWidth;
    m.height = (kAreaTop - kAreaBottom) * kCanvasHeight;
    m.char_width = 6.0;
    m.line_height = 13;
    m.marker_radius = 5;
    std::vector<std::pair<double, double>> at;
    std::vector<std::string> names;
    const std::vector<size_t> noise = within_noise_of(points, colour);
    for (size_t i = 0; i < points.size(); ++i) {
      const PlotPoint& p = points[i];
      at.push_back({std::log10(p.time_ms / x_lo) / std::log10(x_hi / x_lo) * m.width,
                    std::log10(error(p) / y_lo) / std::log10(y_hi / y_lo) * m.height});
      // Off the front only because a better point is as fast within the timing noise: said on its label.
      names.push_back(noise[i] == SIZE_MAX ? p.label : p.label + " (within noise of " + points[noise[i]].label + ")");
    }
    gp << "unset label\nunset arrow\n";
    for (const PlacedLabel& l : layout_labels(at, names, m)) {
      for (size_t i = 0; i < l.lines.size(); ++i) {
        double centre = l.top - (double(i) + 0.5) * m.line_height;
        gp << "set label " << quote(l.lines[i]) << " at graph " << l.left / m.width << ", graph " << centre / m.height
           << " left font 'Sans,9' front\n";
      }
      if (l.leader) {
        // From the point to the nearest point of the text block.
        double tx = std::clamp(l.x, l.left, l.right), ty = std::clamp(l.y, l.bottom, l.top);
        gp << "set arrow from graph " << l.x / m.width << ", graph " << l.y / m.height << " to graph " << tx / m.width
           << ", graph " << ty / m.height << " nohead lw 0.8 lc rgb '#8c8c8c' back\n";
      }
    }
    for (int loop = 0; loop < 2; ++loop) {
      gp << "$points" << panel << loop << " << EOD\n";
      for (const PlotPoint& p : points)
        if (is_raycaster(p.label) == (loop == 1))
          gp << p.time_ms << " " << error(p) << " " << p.lo() << " " << p.hi() << "\n";
      gp << "EOD\n";
    }
    gp << "$front" << panel << " << EOD\n";
    for (size_t i : pareto_front(points, colour)) gp << points[i].time_ms << " " << error(points[i]) << "\n";
    gp << "EOD\n";
    gp << "plot $front" << panel << " using 1:2 with lines lw 2 lc rgb '#d62728' title 'Pareto front', "
       << "$points" << panel << "0 " << style << " pt 7 ps 1.1 lc rgb '#1f77b4' title " << quote(axes.raster_key)
       << ", $points" << panel << "1 " << style << " pt 5 ps 1.0 lc rgb '#ff7f0e' title " << quote(axes.raycaster_key)
       << "\n";
  }
  gp << "unset multiplot\n";
  plot_into(set, png, gp.str());
}

void plot_sweep(OutputSet& set, const std::filesystem::path& png, const std::vector<SweepPoint>& epsilon,
                const std::vector<SweepPoint>& bias) {
  std::filesystem::path tmp = set.stage_path(png);
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1400,560 font 'Sans,10'\nset output " << quote(tmp.string()) << "\n";
  gp << "set multiplot layout 1,2 title 'shadow tolerance: too small gives acne (darker), too large detaches shadows "
        "(brighter)' font 'Sans,12'\n";
  gp << "set logscale x\nset logscale y\nset grid\nset ylabel 'pixels (+1)'\nset key top center\n";
  for (int panel = 0; panel < 2; ++panel) {
    const auto& pts = panel == 0 ? epsilon : bias;
    gp << "set xlabel "
       << quote(panel == 0 ? "raycaster shadow-ray epsilon (world units, fixed)"
                           : "rasterizer shadow-map bias (relative)")
       << "\nset title " << quote(panel == 0 ? "raytrace: shadow-ray epsilon" : "raster: shadow-map depth bias")
       << "\n";
    gp << "$s" << panel << " << EOD\n";
    for (const SweepPoint& p : pts)
      gp << std::max(p.tolerance, 1e-9) << " " << p.darker + 1 << " " << p.brighter + 1 << "\n";
    gp << "EOD\nplot $s" << panel << " using 1:2 with linespoints lw 2 pt 7 title 'darker than reference (acne)', "
       << "$s" << panel << " using 1:3 with linespoints lw 2 pt 5 title 'brighter than reference (leak / detached)'\n";
  }
  gp << "unset multiplot\n";
  plot_into(set, png, gp.str());
}

}  // namespace rastray::cli
