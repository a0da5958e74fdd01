#include "cli/accuracy/roots.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli/accuracy/plot.h"
#include "cli/accuracy/stiff_tori.h"
#include "cli/cli_common.h"
#include "cli/gnuplot.h"
#include "cli/input_identity.h"
#include "cli/output_dir.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/primitive_hit.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "renderers/renderers.h"

namespace rastray::cli {

namespace {

constexpr uint32_t kMiss = 0xFFFFFFFFu;

// The scene's analytic shapes alone, unshadowed: what both loops spend on them is what the plot compares.
Scene shapes_only(const Scene& scene) {
  Scene s = scene;
  s.positions.clear();
  s.normals.clear();
  s.uvs.clear();
  s.triangles.clear();
  s.spheres.clear();
  s.meshes.clear();
  s.input_index.clear();
  for (PointLight& l : s.lights) l.casts_shadows = false;
  return s;
}

// Per pixel: the first shape the camera ray meets and its t, by `hit` (a root finder, or the reference).
struct ShapeHits {
  std::vector<double> t, depth;
  std::vector<uint32_t> prim;
};
template <class Hit>
ShapeHits trace_shapes(const Scene& s, Hit hit) {
  const CameraFrame cam(s.camera);
  const size_t n = size_t(cam.width) * cam.height;
  ShapeHits h{std::vector<double>(n, INFINITY), std::vector<double>(n, INFINITY), std::vector<uint32_t>(n, kMiss)};
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const PrimaryRay r = primary_ray(cam, x, y);
      const size_t i = size_t(y) * cam.width + x;
      for (size_t a = 0; a < s.analytic.size(); ++a) {
        std::optional<double> t = hit(s.analytic[a], r.ray, r.t_min, r.t_max);
        if (t && *t < h.t[i]) h.t[i] = *t, h.prim[i] = s.analytic_prim(a);
      }
      if (h.prim[i] != kMiss) h.depth[i] = h.t[i] * glm::dot(r.ray.dir, cam.forward);
    }
  return h;
}

// How many of the camera rays tested against a torus its bound rejected before any root finding.
struct BoundCount {
  uint64_t tested = 0, rejected = 0;
};
BoundCount bound_count(const Scene& s, const geometry::RootFinding& finding) {
  const CameraFrame cam(s.camera);
  BoundCount n;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const PrimaryRay r = primary_ray(cam, x, y);
      for (const AnalyticShape& shape : s.analytic) {
        auto* torus = std::get_if<geometry::Torus>(&shape.shape);
        if (!torus) continue;
        geometry::RootStats stats;
        geometry::ray_torus(r.ray, *torus, r.t_min, r.t_max, finding, &stats);
        ++n.tested;
        n.rejected += stats.bound_rejected;
      }
    }
  return n;
}

struct Errors {
  uint64_t silhouette = 0;  // pixels hit on one side only
  double rel_mean = 0, rel_max = 0, ulps_mean = 0, ulps_max = 0;  // where both hit
};
// Against the reference: `depth` per pixel (INFINITY: no hit), in double for the root finders.
Errors errors_of(const std::vector<double>& depth, const ShapeHits& ref) {
  Errors e;
  uint64_t both = 0;
  for (size_t i = 0; i < depth.size(); ++i) {
    bool a = std::isfinite(depth[i]), b = ref.prim[i] != kMiss;
    if (a != b) ++e.silhouette;
    if (!a || !b) continue;
    double diff = std::abs(depth[i] - ref.depth[i]);
    double ulps = diff / (std::nextafter(ref.depth[i], INFINITY) - ref.depth[i]);
    e.rel_mean += diff / ref.depth[i];
    e.rel_max = std::max(e.rel_max, diff / ref.depth[i]);
    e.ulps_mean += ulps;
    e.ulps_max = std::max(e.ulps_max, ulps);
    ++both;
  }
  if (both) e.rel_mean /= double(both), e.ulps_mean /= double(both);
  return e;
}

// The fastest of three renders: the time the plot shows.
RenderRun fastest(const std::string& renderer, const Scene& s, const RenderOptions& o) {
  RenderRun best = render_with(renderer, s, o);
  for (int k = 0; k < 2; ++k) {
    RenderRun again = render_with(renderer, s, o);
    if (again.time_s < best.time_s) best = std::move(again);
  }
  return best;
}

struct RootVariant {
  std::string label;
  geometry::RootFinding finding;
};
std::vector<RootVariant> root_variants() {
  using geometry::RootBound;
  using geometry::RootFinder;
  auto f = [](RootFinder m, RootBound b = RootBound::Sphere, double tol = 1e-12, int steps = 256) {
    return geometry::RootFinding{m, b, tol, steps};
  };
  return {{"rt isolate", f(RootFinder::Isolate)},
          {"rt isolate box", f(RootFinder::Isolate, RootBound::Box)},
          {"rt isolate no bound", f(RootFinder::Isolate, RootBound::None)},
          {"rt closed-form", f(RootFinder::ClosedForm)},
          {"rt sturm", f(RootFinder::Sturm)},
          {"rt newton", f(RootFinder::Newton)},
          {"rt march 64", f(RootFinder::March, RootBound::Sphere, 1e-6, 64)},
          {"rt march 1024", f(RootFinder::March, RootBound::Sphere, 1e-9, 1024)}};
}

struct RootsResult {
  double pixels = 0;  // of the frame: the silhouette error's denominator
  nlohmann::json rows = nlohmann::json::array(), stiff = nlohmann::json::array();
  std::vector<PlotPoint> points;
  std::string csv = "label,renderer,time_s,silhouette_px,depth_rel_mean,depth_rel_max,depth_ulps_mean,depth_ulps_max\n";
};

void add_row(RootsResult& r, const std::string& label, const std::string& renderer, double time_s, const Errors& e,
             std::optional<BoundCount> bound = std::nullopt) {
  const double pixels = r.pixels;
  r.rows.push_back({{"label", label},
                    {"torus_rays", bound ? nlohmann::json(bound->tested) : nlohmann::json()},
                    {"bound_rejected", bound ? nlohmann::json(bound->rejected) : nlohmann::json()},
                    {"renderer", renderer},
                    {"time_s", time_s},
                    {"silhouette_px", e.silhouette},
                    {"depth_rel_mean", e.rel_mean},
                    {"depth_rel_max", e.rel_max},
                    {"depth_ulps_mean", e.ulps_mean},
                    {"depth_ulps_max", e.ulps_max}});
  r.points.push_back({label, time_s * 1e3, e.rel_mean, double(e.silhouette) / pixels});
  char line[400];
  std::snprintf(line, sizeof line, "%s,%s,%.6f,%llu,%.4g,%.4g,%.4g,%.4g\n", label.c_str(), renderer.c_str(), time_s,
                (unsigned long long)e.silhouette, e.rel_mean, e.rel_max, e.ulps_mean, e.ulps_max);
  r.csv += line;
  std::printf(
      "%-22s %9.2f %10llu %11.3g %11.3g %11.3g %9s\n", label.c_str(), time_s * 1e3, (unsigned long long)e.silhouette,
      e.rel_mean, e.rel_max, e.ulps_max,
      bound ? (std::to_string(100 * bound->rejected / std::max<uint64_t>(1, bound->tested)) + " %").c_str() : "");
}

// The root finders on the stiff tori: a table and JSON rows.
void stiff_table(RootsResult& r) {
  std::printf(
      "\nstiff tori (each ray against the double-double reference root):\n%-16s %-18s %5s %6s %6s %6s %9s %9s %7s\n",
      "case", "finder", "rays", "missed", "false", "wrong", "ulps med", "ulps max", "ns/ray");
  for (const StiffTorusCase& c : stiff_tori()) {
    for (const RootVariant& v : root_variants()) {
      FinderOnCase f = run_finder(c, v.finding);
      std::printf("%-16s %-18s %5d %6d %6d %6d %9.3g %9.3g %7.0f\n", c.name.c_str(), v.label.c_str() + 3, f.rays,
                  f.missed, f.false_hits, f.wrong_root, f.median_ulps, f.max_ulps, f.time_ns);
      r.stiff.push_back({{"case", c.name},
                         {"what", c.what},
                         {"finder", v.label.substr(3)},
                         {"rays", f.rays},
                         {"reference_hits", f.reference_hits},
                         {"missed", f.missed},
                         {"false_hits", f.false_hits},
                         {"wrong_root", f.wrong_root},
                         {"ulps_median", f.median_ulps},
                         {"ulps_max", f.max_ulps},
                         {"ns_per_ray", f.time_ns}});
    }
  }
}

}  // namespace

int run_roots(const RootsArgs& a) {
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.size, load_s, a.memory);
  if (scene.analytic.empty())
    throw InputError((a.scene.empty() ? std::string("the built-in scene") : a.scene) +
                     ": --roots needs a scene with tori, cylinders or capsules (e.g. assets/scenes/torus.json)");
  refuse_folder_onto_input("--out", a.out, {"roots.json", "roots.csv", "roots.png"}, scene.input_files);
  check_output_dir(a.out);
  const Scene shapes = shapes_only(scene);
  const double pixels = double(shapes.camera.width) * shapes.camera.height;
  RenderOptions base;
  base.threads = a.threads;
  base.memory = a.memory;

  progress("reference: every pixel's first shape, each root polished in double-double");
  ShapeHits ref = trace_shapes(shapes, [](const AnalyticShape& s, const geometry::Ray& ray, double lo, double hi) {
    return intersect_shape_reference(s, ray, lo, hi);
  });
  RootsResult r;
  r.pixels = pixels;
  std::printf("%-22s %9s %10s %11s %11s %11s %9s\n", "variant", "time ms", "silhouette", "depth rel", "rel max",
              "ulps max", "rejected");
  for (const RootVariant& v : root_variants()) {
    progress("variant: " + v.label);
    RenderOptions o = base;
    o.roots = v.finding;
    RenderRun run = fastest("raytrace", shapes, o);
    ShapeHits mine = trace_shapes(shapes, [&](const AnalyticShape& s, const geometry::Ray& ray, double lo, double hi) {
      return intersect_shape(s, ray, lo, hi, v.finding);
    });
    add_row(r, v.label, "raytrace", run.time_s, errors_of(mine.depth, ref), bound_count(shapes, v.finding));
  }
  for (int level = 8; level <= 1024; level *= 2) {
    std::string label = "raster tess " + std::to_string(level);
    progress("variant: " + label);
    RenderOptions o = base;
    o.tessellation = level;
    RenderRun run = fastest("raster", shapes, o);
    std::vector<double> depth(run.frame.depth.begin(), run.frame.depth.end());
    for (size_t i = 0; i < depth.size(); ++i)
      if (run.frame.prim[i] == kMiss) depth[i] = INFINITY;
    add_row(r, label, "raster", run.time_s, errors_of(depth, ref));
  }
  stiff_table(r);

  nlohmann::json report = {{"scene", a.scene.empty() ? std::string("default") : a.scene},
                           {"width", shapes.camera.width},
                           {"height", shapes.camera.height},
                           {"threads", a.threads},
                           {"reference",
                            "per pixel, the first torus, cylinder or capsule; each root (the torus by "
                            "isolation) polished by Newton in double-double"},
                           {"variants", r.rows},
                           {"stiff_tori", r.stiff}};
  const std::filesystem::path out(a.out);
  OutputSet set(scene.input_files,
                {out / ".rastray-roots.files", [](const std::string& name) { return name.rfind("roots.", 0) == 0; }});
  set.create_folder(out);
  set.add(out / "roots.json", report.dump(2) + "\n");
  set.add(out / "roots.csv", r.csv);
  bool plots = gnuplot_available();
  if (plots) {
    PlotAxes axes;
    axes.left_title = "depth error against time";
    axes.right_title = "silhouette error against time";
    axes.right_label = "pixels hit on one side only (fraction of pixels; 1e-7: none)";
    axes.left_floor = 1e-17;
    axes.left_label = "depth error, mean relative to the double-double reference (1e-17: none)";
    axes.time_label = run_time_label(a.threads, "run time of the shapes alone", false);
    plot_accuracy(set, out / "roots.png", r.points,
                  "root finding or tessellate: " + report["scene"].get<std::string>() + " at " + a.size, axes);
  }
  set.commit();
  if (a.json) print_json(report);
  std::printf("wrote %s/roots.json, roots.csv%s\n", a.out.c_str(), plots ? ", roots.png" : "");
  if (!plots) std::fprintf(stderr, "warning: no plot: gnuplot not found (apt-get install gnuplot-nox)\n");
  return 0;
}

}  // namespace rastray::cli
