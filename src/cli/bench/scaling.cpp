#include "cli/bench/scaling.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "cli/bench/generated.h"
#include "cli/bench/rays.h"
#include "cli/bench/report.h"
#include "cli/cli_common.h"
#include "cli/gnuplot.h"
#include "cli/peers/embree_peer.h"
#include "common/image/image_io.h"
#include "raytrace/bvh.h"
#include "renderers/renderers.h"

namespace rastray::bench {

namespace {

const std::vector<std::string> kSeries = {"raster", "gl",           "raytrace",      "raytrace-visibility",
                                          "embree", "raster-naive", "raytrace-naive"};

struct Context {
  const ScalingOptions& o;
  std::unique_ptr<peers::EmbreeDevice> embree;
  bool gl = false;
  Scaling result;
};

// Build + primary rays + shadow rays: what Embree does of a raytrace frame (no shading), and the same
// for our BVH, so the two curves compare like with like.
double visibility_seconds(const Scene& scene, const SuiteOptions& o, const peers::EmbreeDevice* device) {
  const int threads = resolve_threads(o.render.threads);
  const geometry::RayTriangleTest test{o.render.ray_triangle, o.render.precision, o.render.roots};
  std::vector<ShadowRay> shadow;
  {
    raytrace::Bvh bvh(scene, threads);
    shadow = visible_shadow_rays(scene, bvh, o.render);
  }
  std::vector<uint32_t> prim;
  std::vector<PaddedCounters> counters(static_cast<size_t>(threads));
  int runs = std::min(o.runs, 3);
  Stats s = measure(1, runs, [&] {
    if (device) {
      peers::EmbreeScene e(*device, scene);
      primary_visibility(scene, threads, prim,
                         [&](const geometry::Ray& r, double t0, double t1, int) { return e.intersect(r, t0, t1); });
      count_occluded(shadow, threads,
                     [&](const geometry::Ray& r, double t0, double t1, int) { return e.occluded(r, t0, t1); });
    } else {
      raytrace::Bvh bvh(scene, threads);
      primary_visibility(scene, threads, prim, [&](const geometry::Ray& r, double t0, double t1, int w) {
        auto h = bvh.closest(r, t0, t1, test, counters[size_t(w)].counters);
        return h ? h->prim : kNoPrim;
      });
      count_occluded(shadow, threads, [&](const geometry::Ray& r, double t0, double t1, int w) {
        return bvh.occluded(r, t0, t1, test, counters[size_t(w)].counters);
      });
    }
  });
  return s.median;
}

void measure_point(Context& c, const std::string& sweep, size_t triangles, int side) {
  Scene scene = sphere_scene(triangles, side, side);
  const size_t pixels = size_t(side) * side, tris = scene.triangles.size();
  const SuiteOptions& o = c.o.suite;
  int runs = std::min(o.runs, 3);
  cli::progress("bench --scaling: " + sweep + " " + std::to_string(tris) + " triangles, " + std::to_string(side) +
                "^2");
  for (const std::string& series : kSeries) {
    ScalingPoint p{sweep, series, tris, pixels, std::nullopt, ""};
    bool naive = series.find("naive") != std::string::npos;
    if (naive && double(tris) * double(pixels) > c.o.naive_budget) {
      p.skipped = "triangles x pixels above " + std::to_string(c.o.naive_budget);
    } else if (series == "gl" && !c.gl) {
      p.skipped = "gl unavailable";
    } else if (series == "embree" && !c.embree) {
      p.skipped = peers::embree_version();
    } else if (series == "embree" || series == "raytrace-visibility") {
      p.seconds = visibility_seconds(scene, o, series == "embree" ? c.embree.get() : nullptr);
    } else {
      try {
        // Naive loops: no warm-up (their first run warms as much as it needs), but three runs still, as a single
        // run on a shared machine may land on a disturbance and bend the slope the plot is there to show.
        p.seconds =
            measure_reported(naive ? 0 : 1, runs, [&] {
              return series == "gl" ? gl_frame_seconds(scene, o.render) : render_with(series, scene, o.render).time_s;
            }).median;
      } catch (const std::exception& e) {
        p.skipped = e.what();
        if (series == "gl") c.gl = false;
      }
    }
    c.result.points.push_back(p);
  }
}

// The data file gnuplot reads: one block per sweep and series, "x seconds" lines.
std::string data_text(const Scaling& s) {
  std::ostringstream out;
  for (const char* sweep : {"triangles", "pixels"})
    for (const std::string& series : kSeries) {
      out << "# " << sweep << " " << series << "\n";
      int lines = 0;
      for (const ScalingPoint& p : s.points)
        if (p.sweep == sweep && p.series == series && p.seconds) {
          out << (p.sweep == std::string("triangles") ? p.triangles : p.pixels) << " " << *p.seconds << "\n";
          ++lines;
        }
      if (lines == 0) out << "NaN NaN\n";  // keeps the block (gnuplot counts blocks by blank-line pairs)
      out << "\n\n";
    }
  return out.str();
}

std::string plot_script(const ScalingOptions& o, const std::string& data, const std::string& png) {
  std::ostringstream g;
  g << "set terminal pngcairo size 1600,700 font ',11'\nset output '" << png << "'\n"
    << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\nset key bottom right\n"
    << "set ylabel 'time (s)'\nset multiplot layout 1,2\n";
  const char* styles[] = {"lw 2 lc rgb '#1f77b4'",      "lw 2 dt 2 lc rgb '#1f77b4'", "lw 2 lc rgb '#d62728'",
                          "lw 2 dt 3 lc rgb '#d62728'", "lw 2 dt 2 lc rgb '#ff7f0e'", "lw 2 lc rgb '#2ca02c'",
                          "lw 2 lc rgb '#9467bd'"};
  auto panel = [&](int block0, const std::string& title, const std::string& xlabel) {
    g << "set title '" << title << "'\nset xlabel '" << xlabel << "'\nplot ";
    for (size_t i = 0; i < kSeries.size(); ++i)
      g << (i ? ", " : "") << "'" << data << "' index " << block0 + int(i) << " using 1:2 with linespoints "
        << styles[i] << " title '" << kSeries[i] << "'";
    g << "\n";
  };
  panel(0, "time against triangles, " + std::to_string(o.triangles_side) + "^2 pixels", "triangles");
  panel(int(kSeries.size()), "time against pixels, sphere of " + std::to_string(o.pixels_triangles) + " triangles",
        "pixels");
  g << "unset multiplot\n";
  return g.str();
}

}  // namespace

Scaling run_scaling(const ScalingOptions& options) {
  Context c{options, nullptr, is_renderer("gl"), {}};
  if (peers::embree_available())
    c.embree = std::make_unique<peers::EmbreeDevice>(resolve_threads(options.suite.render.threads));
  else
    c.result.notes.push_back(peers::embree_version());
  if (!c.gl) c.result.notes.push_back("gl unavailable: this build has no GL reference renderer");
  for (size_t t : options.triangle_counts) measure_point(c, "triangles", t, options.triangles_side);
  for (int side : options.sides) measure_point(c, "pixels", options.pixels_triangles, side);
  c.result.notes.push_back(
      "naive loops skipped where triangles x pixels > " + std::to_string(size_t(options.naive_budget)) +
      " (they would take more than a few seconds each); every point is the median of up to 3 runs (the "
      "naive ones without a warm-up run)");
  c.result.notes.push_back(
      "embree = its build + primary rays + shadow rays; raytrace-visibility = the same three for our BVH");

  return c.result;
}

void add_scaling_files(OutputSet& set, const std::filesystem::path& dir, const ScalingOptions& options, Scaling& s) {
  std::string data = data_text(s);
  set.add(dir / "scaling.dat", data);
  // The script kept names the files where they will be; the one gnuplot runs now, where they are staged.
  set.add(dir / "scaling.gp", plot_script(options, (dir / "scaling.dat").string(), (dir / "scaling.png").string()));
  std::ostringstream csv;
  csv << "sweep,series,triangles,pixels,seconds,skipped\n";
  for (const ScalingPoint& p : s.points)
    csv << p.sweep << "," << p.series << "," << p.triangles << "," << p.pixels << ","
        << (p.seconds ? std::to_string(*p.seconds) : "") << ",\"" << p.skipped << "\"\n";
  set.add(dir / "scaling.csv", csv.str());
  if (cli::gnuplot_available()) {
    cli::plot_into(set, dir / "scaling.png",
                   plot_script(options, set.stage_path(dir / "scaling.dat").string(),
                               set.stage_path(dir / "scaling.png").string()));
    s.plot = (dir / "scaling.png").string();
  } else {
    s.notes.push_back("gnuplot not found: wrote scaling.dat and scaling.gp only (apt install gnuplot-nox)");
  }
}

void print_scaling(std::ostream& out, const Scaling& s) {
  out << "scaling (median seconds; '-' skipped)\n";
  for (const char* sweep : {"triangles", "pixels"}) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%-12s%-10s", "triangles", "pixels");
    out << "sweep over " << sweep << "\n";
    out << buf;
    for (const std::string& series : kSeries) {
      std::snprintf(buf, sizeof buf, "%-21s", series.c_str());
      out << buf;
    }
    out << "\n";
    std::map<std::pair<size_t, size_t>, std::map<std::string, const ScalingPoint*>> table;
    for (const ScalingPoint& p : s.points)
      if (p.sweep == sweep) table[{p.triangles, p.pixels}][p.series] = &p;
    for (auto& [key, row] : table) {
      std::snprintf(buf, sizeof buf, "%-12zu%-10zu", key.first, key.second);
      out << buf;
      for (const std::string& series : kSeries) {
        auto it = row.find(series);
        std::string v = it != row.end() && it->second->seconds ? time_text(*it->second->seconds) : "-";
        std::snprintf(buf, sizeof buf, "%-21s", v.c_str());
        out << buf;
      }
      out << "\n";
    }
  }
  for (const std::string& n : s.notes) out << "  note: " << n << "\n";
  if (!s.plot.empty()) out << "wrote " << s.plot << "\n";
}

nlohmann::json scaling_json(const Scaling& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const ScalingPoint& p : s.points) {
    nlohmann::json j = {{"sweep", p.sweep}, {"series", p.series}, {"triangles", p.triangles}, {"pixels", p.pixels}};
    j["seconds"] = p.seconds ? nlohmann::json(*p.seconds) : nlohmann::json(nullptr);
    if (!p.skipped.empty()) j["skipped"] = p.skipped;
    points.push_back(j);
  }
  return {{"points", points}, {"notes", s.notes}, {"plot", s.plot}};
}

}  // namespace rastray::bench
