#include "cli/bench/accel_sweep.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/bench/generated.h"
#include "cli/bench/report.h"
#include "cli/bench/stats.h"
#include "cli/cli_common.h"
#include "cli/gnuplot.h"
#include "common/image/cost_image.h"
#include "common/scene/load/scene_loader.h"
#include "common/util/parallel.h"
#include "raytrace/accel/accelerator.h"
#include "renderers/renderers.h"

namespace rastray::bench {

namespace {

// A mesh nobody here made, when Debian's assimp-testmodels is installed.
constexpr const char* kRealMesh = "/usr/share/assimp/models/OBJ/WusonOBJ.obj";

std::vector<std::string> rung_names() {
  std::vector<std::string> r;
  for (const auto& [e, name] : kAccelNames) r.push_back("accel:" + std::string(name));
  for (const auto& [e, name] : kRasterTraversalNames) r.push_back("raster:" + std::string(name));
  return r;
}

// Rungs whose work grows as triangles x pixels whatever the scene (one object holds most triangles).
bool every_primitive(const std::string& rung) {
  return rung == "accel:none" || rung == "accel:sphere" || rung == "accel:box" || rung == "raster:screen";
}

double mean_of(std::span<const uint32_t> v) { return cost_figures(v).mean; }

constexpr double kSlowFrame = 2.0;  // seconds: a frame this slow is timed once

struct Context {
  const AccelSweepOptions& o;
  AccelSweep result;
};

void measure_rung(Context& c, const std::string& label, const Scene& scene, const std::string& rung) {
  AccelPoint p;
  p.scene = label;
  p.rung = rung;
  p.triangles = scene.triangles.size();
  const double tp = double(scene.primitive_count()) * scene.camera.width * scene.camera.height;
  if (every_primitive(rung) && tp > c.o.every_pixel_budget) {
    p.skipped = "triangles x pixels above the budget";
    c.result.points.push_back(p);
    return;
  }
  const bool ray = rung.rfind("accel:", 0) == 0;
  const std::string name = rung.substr(rung.find(':') + 1);
  RenderOptions o = c.o.suite.render;
  for (const auto& [e, n] : kAccelNames)
    if (ray && n == name) o.accel = e;
  for (const auto& [e, n] : kRasterTraversalNames)
    if (!ray && n == name) o.raster_traversal = e;
  const int runs = std::min(c.o.suite.runs, 3);
  const char* renderer = ray ? "raytrace" : "raster";
  cli::progress("bench --accel-sweep: " + label + " " + rung);
  if (ray) {
    const int threads = resolve_threads(o.threads);
    p.build_s = measure(1, runs, [&] { raytrace::make_accelerator(scene, o.accel, threads); }).median;
    p.memory_bytes = raytrace::make_accelerator(scene, o.accel, threads)->memory_bytes();
  }
  // The work per pixel, from a first frame with the cost maps; it is also the warm-up, and for a frame of more
  // than kSlowFrame seconds (the failure cases) the only run timed.
  o.cost_map = true;
  RenderRun first = render_with(renderer, scene, o);
  const CostMap& cost = first.frame.cost;
  p.tests_per_pixel = mean_of(cost.of(ray ? CostKind::PrimaryTests : CostKind::EdgeTests));
  p.nodes_per_pixel = mean_of(cost.of(CostKind::PrimaryNodes));
  o.cost_map = false;
  p.frame_s = first.time_s > kSlowFrame ? first.time_s
                                        : measure_reported(0, runs, [&] { return render_with(renderer, scene, o).time_s; })
                                              .median;
  p.shadow_per_pixel = mean_of(cost.of(CostKind::ShadowTests));
  c.result.points.push_back(p);
}

void measure_scene(Context& c, const std::string& label, const Scene& scene) {
  for (const std::string& rung : rung_names()) measure_rung(c, label, scene, rung);
}

bool is_sphere_point(const AccelPoint& p) { return p.scene.rfind("sphere:", 0) == 0; }

std::string data_text(const AccelSweep& s) {
  std::ostringstream out;
  for (const std::string& rung : rung_names()) {
    out << "# " << rung << ": triangles frame_s tests_per_pixel\n";
    int lines = 0;
    for (const AccelPoint& p : s.points)
      if (is_sphere_point(p) && p.rung == rung && p.frame_s) {
        out << p.triangles << " " << *p.frame_s << " " << std::max(p.tests_per_pixel, 1e-3) << "\n";
        ++lines;
      }
    if (lines == 0) out << "NaN NaN NaN\n";
    out << "\n\n";
  }
  return out.str();
}

std::string slope_text(const AccelSweep& s, const std::string& rung, const std::string& y) {
  std::optional<double> k = fitted_slope(s, rung, y);
  if (!k) return rung.substr(rung.find(':') + 1);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s (slope %.2f)", rung.substr(rung.find(':') + 1).c_str(), *k);
  return buf;
}

std::string plot_script(const AccelSweep& s, int side, const std::string& data, const std::string& png) {
  std::ostringstream g;
  g << "set terminal pngcairo size 1600,1300 font ',11'\nset output '" << png << "'\n"
    << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\nset key outside right\n"
    << "set xlabel 'triangles (UV sphere, " << side << "^2 pixels)'\nset multiplot layout 2,2\n";
  const char* colours[] = {"#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e", "#9467bd", "#d62728", "#1f77b4",
                           "#7f7f7f", "#8c564b", "#2ca02c", "#e377c2"};
  const std::vector<std::string> rungs = rung_names();
  auto panel = [&](bool ray, int column, const std::string& title, const std::string& ylabel) {
    g << "set title '" << title << "'\nset ylabel '" << ylabel << "'\nplot ";
    bool first = true;
    for (size_t i = 0; i < rungs.size(); ++i) {
      if ((rungs[i].rfind("accel:", 0) == 0) != ray) continue;
      g << (first ? "" : ", ") << "'" << data << "' index " << i << " using 1:" << column
        << " with linespoints lw 2 pt 7 lc rgb '" << colours[i] << "' title '"
        << slope_text(s, rungs[i], column == 2 ? "frame_s" : "tests_per_pixel") << "'";
      first = false;
    }
    g << "\n";
  };
  panel(true, 2, "raycaster: frame time (build included)", "seconds");
  panel(true, 3, "raycaster: primitive tests per primary ray", "tests per pixel");
  panel(false, 2, "rasterizer: frame time", "seconds");
  panel(false, 3, "rasterizer: edge-function tests per pixel", "tests per pixel");
  g << "unset multiplot\n";
  return g.str();
}

std::string bytes_text(size_t b) {
  char buf[32];
  if (b >= 1 << 20)
    std::snprintf(buf, sizeof buf, "%.1f MB", double(b) / (1 << 20));
  else
    std::snprintf(buf, sizeof buf, "%.1f kB", double(b) / 1024);
  return buf;
}

}  // namespace

std::optional<double> fitted_slope(const AccelSweep& s, const std::string& rung, const std::string& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const AccelPoint& p : s.points) {
    if (!is_sphere_point(p) || p.rung != rung || !p.frame_s) continue;
    const double v = y == "frame_s" ? *p.frame_s : p.tests_per_pixel;
    if (!(v > 0)) continue;
    const double lx = std::log10(double(p.triangles)), ly = std::log10(v);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  if (n < 2 || sxx * n - sx * sx <= 0) return std::nullopt;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

AccelSweep run_accel_sweep(const AccelSweepOptions& options) {
  Context c{options, {}};
  const int side = options.side;
  c.result.side = side;
  for (size_t t : options.triangle_counts) {
    Scene scene = sphere_scene(t, side, side);
    measure_scene(c, "sphere:" + std::to_string(t), scene);
  }
  {
    Scene scene = default_scene();
    resize_camera(scene, side, side);
    measure_scene(c, "default scene", scene);
  }
  if (std::filesystem::exists(kRealMesh)) {
    Scene scene = load_scene(kRealMesh);
    resize_camera(scene, side, side);
    measure_scene(c, "WusonOBJ.obj", scene);
  } else {
    c.result.notes.push_back(std::string(kRealMesh) + " not installed (apt install assimp-testmodels): no real mesh");
  }
  measure_scene(c, "stadium:100000", stadium_scene(100000, side, side));
  measure_scene(c, "unequal:100000", unequal_scene(100000, side, side));
  c.result.notes.push_back("every point: the median of up to 3 runs after a warm-up (frames over 2 s: the warm-up "
                           "alone, with the cost maps on); the raycaster's frame time includes building its "
                           "structure; tests and nodes per pixel are the primary ray's");
  c.result.notes.push_back("none, sphere, box and raster:screen are skipped where triangles x pixels > " +
                           std::to_string(size_t(options.every_pixel_budget)));
  return c.result;
}

void add_accel_sweep_files(OutputSet& set, const std::filesystem::path& dir, AccelSweep& s) {
  set.add(dir / "accel_sweep.dat", data_text(s));
  const int side = s.side;
  set.add(dir / "accel_sweep.gp",
          plot_script(s, side, (dir / "accel_sweep.dat").string(), (dir / "accel_sweep.png").string()));
  std::ostringstream csv;
  csv << "scene,rung,triangles,frame_s,build_s,memory_bytes,tests_per_pixel,nodes_per_pixel,shadow_tests_per_pixel,"
         "skipped\n";
  for (const AccelPoint& p : s.points)
    csv << p.scene << "," << p.rung << "," << p.triangles << "," << (p.frame_s ? std::to_string(*p.frame_s) : "")
        << "," << p.build_s << "," << p.memory_bytes << "," << p.tests_per_pixel << "," << p.nodes_per_pixel << ","
        << p.shadow_per_pixel << ",\"" << p.skipped << "\"\n";
  set.add(dir / "accel_sweep.csv", csv.str());
  if (cli::gnuplot_available()) {
    cli::plot_into(set, dir / "accel_sweep.png",
                   plot_script(s, side, set.stage_path(dir / "accel_sweep.dat").string(),
                               set.stage_path(dir / "accel_sweep.png").string()));
    s.plot = (dir / "accel_sweep.png").string();
  } else {
    s.notes.push_back("gnuplot not found: wrote accel_sweep.dat and accel_sweep.gp only (apt install gnuplot-nox)");
  }
}

void print_accel_sweep(std::ostream& out, const AccelSweep& s) {
  std::string scene;
  for (const AccelPoint& p : s.points) {
    if (p.scene != scene) {
      scene = p.scene;
      char head[160];
      std::snprintf(head, sizeof head, "\n%s (%zu triangles)\n  %-20s %10s %10s %10s %10s %10s %10s\n", scene.c_str(),
                    p.triangles, "rung", "frame", "build", "memory", "tests/px", "nodes/px", "shadow/px");
      out << head;
    }
    char line[200];
    if (!p.frame_s)
      std::snprintf(line, sizeof line, "  %-20s %10s (%s)\n", p.rung.c_str(), "-", p.skipped.c_str());
    else
      std::snprintf(line, sizeof line, "  %-20s %10s %10s %10s %10.1f %10.1f %10.1f\n", p.rung.c_str(),
                    time_text(*p.frame_s).c_str(), p.rung[0] == 'a' ? time_text(p.build_s).c_str() : "-",
                    p.rung[0] == 'a' ? bytes_text(p.memory_bytes).c_str() : "-", p.tests_per_pixel, p.nodes_per_pixel,
                    p.shadow_per_pixel);
    out << line;
  }
  out << "\nfitted slopes over the spheres (log-log; time, tests per pixel):\n";
  for (const std::string& rung : rung_names()) {
    auto a = fitted_slope(s, rung, "frame_s"), b = fitted_slope(s, rung, "tests_per_pixel");
    char line[120];
    std::snprintf(line, sizeof line, "  %-20s %8s %8s\n", rung.c_str(), a ? std::to_string(*a).substr(0, 5).c_str() : "-",
                  b ? std::to_string(*b).substr(0, 5).c_str() : "-");
    out << line;
  }
  for (const std::string& n : s.notes) out << "  note: " << n << "\n";
  if (!s.plot.empty()) out << "wrote " << s.plot << "\n";
}

nlohmann::json accel_sweep_json(const AccelSweep& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const AccelPoint& p : s.points) {
    nlohmann::json j = {{"scene", p.scene},
                        {"rung", p.rung},
                        {"triangles", p.triangles},
                        {"frame_s", p.frame_s ? nlohmann::json(*p.frame_s) : nlohmann::json(nullptr)},
                        {"build_s", p.build_s},
                        {"memory_bytes", p.memory_bytes},
                        {"tests_per_pixel", p.tests_per_pixel},
                        {"nodes_per_pixel", p.nodes_per_pixel},
                        {"shadow_tests_per_pixel", p.shadow_per_pixel}};
    if (!p.skipped.empty()) j["skipped"] = p.skipped;
    points.push_back(j);
  }
  nlohmann::json slopes = nlohmann::json::object();
  for (const std::string& rung : rung_names()) {
    auto a = fitted_slope(s, rung, "frame_s"), b = fitted_slope(s, rung, "tests_per_pixel");
    slopes[rung] = {{"frame_s", a ? nlohmann::json(*a) : nlohmann::json(nullptr)},
                    {"tests_per_pixel", b ? nlohmann::json(*b) : nlohmann::json(nullptr)}};
  }
  return {{"points", points}, {"slopes", slopes}, {"notes", s.notes}, {"plot", s.plot}};
}

}  // namespace rastray::bench
