#include "cli/cli_common.h"

#include <unistd.h>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <iostream>

#include "cli/option_checks.h"
#include "common/image/cost_image.h"
#include "common/image/frame_limits.h"
#include "common/scene/load/scene_loader.h"
#include "common/shading/option_settings.h"
#include "common/util/errors.h"

namespace rastray::cli {

void add_memory_budget_option(CLI::App& app, MemoryBudget& budget) {
  budget = MemoryBudget::of_this_machine();
  const std::string default_text = budget.limited() ? memory_text(budget.bytes()) + " here" : "none here";
  app.add_option_function<std::string>(
         "--memory-budget", [&budget](const std::string& text) { budget = parse_memory_budget(text); },
         "refuse, before allocating, what would take more memory than SIZE (bytes, or K, M, G, T: powers of 1024, "
         "e.g. 4G or 512M; none: no check; default: 3/4 of the machine's memory, its cgroup's or RLIMIT_AS, " +
             default_text + ")")
      ->check(memory_budget_size());
}

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--size", o.size, "image size WxH (default: the scene's camera)");
  add_memory_budget_option(app, o.render.memory);
  app.add_option("--threads", o.render.threads, "worker threads (default 0: all cores)")
      ->check(integer_in(0, kMaxThreads));
  app.add_option("--shadow-offset", o.shadow_offset,
                 "where the raycaster's shadow rays start: bound (off the surface by the hit point's rounding-error "
                 "bound; the default) or epsilon (at --shadow-epsilon; the default once either epsilon option is given)");
  app.add_option_function<double>(
         "--shadow-epsilon",
         [&o](double eps) {
           o.render.shadow_epsilon = eps;
           o.epsilon_given = true;
         },
         "raycaster shadow-ray tolerance of --shadow-offset epsilon (world units, default 1e-4, scaled by the "
         "hit point's magnitude)")
      ->check(number_at_least(0));
  app.add_flag_function(
      "--shadow-epsilon-fixed",
      [&o](int64_t) {
        o.render.shadow_epsilon_scaled = false;
        o.epsilon_given = true;
      },
      "use the shadow epsilon as is, not scaled by the hit point's magnitude (selects --shadow-offset epsilon)");
  app.add_option("--shadow-bias", o.render.shadow_bias, "rasterizer shadow-map depth bias (relative)")
      ->check(number_at_least(0));
  app.add_option("--shadow-normal-offset", o.render.shadow_normal_offset,
                 "rasterizer: shadow-map lookups start this many texels off the surface along its normal (default "
                 "1.5; 0 with --shadow-bias 0 shows the map's acne)")
      ->check(number_in(0, 1000));
  app.add_option("--shadow-map-size", o.render.shadow_map_size,
                 "shadow-map texels per cube face side (0: the frame's larger side, 256..2048)")
      ->check(integer_in(0, 8192));
  app.add_option("--sphere-segments", o.render.sphere_segments, "rasterizer sphere tessellation (0: automatic)")
      ->check(integer_in(0, 4096));
  app.add_option("--tessellation", o.render.tessellation,
                 "rasterizer: segments around every torus, cylinder and capsule (and sphere, unless "
                 "--sphere-segments); 0: automatic, chords within 0.02 px")
      ->check(integer_in(0, 4096));
  app.add_option("--root-finder", o.root_finder,
                 "raycaster's torus roots: isolate (the default: derivative isolation, tangent roots kept), "
                 "closed-form (Ferrari), sturm, newton (from the bound's entry) or march (sphere tracing)");
  app.add_option("--root-tolerance", o.render.roots.tolerance,
                 "stop refining a root at this fraction of the bounded chord (default 1e-12)")
      ->check(number_at_least(0));
  app.add_option("--root-steps", o.render.roots.max_steps, "at most this many newton iterations or march steps")
      ->check(integer_in(1, 1000000));
  app.add_option("--bound", o.bound,
                 "bounding volume the torus ray is clipped to first: none, sphere (the default) or box");
  app.add_option("--ray-triangle", o.ray_triangle, "watertight, moller or planar");
  app.add_option("--precision", o.precision, "double or float (ray-triangle arithmetic)");
  app.add_option("--texture-filter", o.texture_filter, "bilinear or nearest");
  app.add_option("--spp", o.render.samples_per_pixel,
                 "samples per pixel, a square: 1, 4, 9, 16, ... 256 (colour averaged)")
      ->check(samples_per_pixel_in(256));
  app.add_option("--edge-functions", o.edge_functions,
                 "rasterizer edge functions: double (exact, antisymmetric), float, fixed4 or fixed8 (sub-pixel bits)");
  app.add_flag("!--no-top-left", o.render.top_left_rule,
               "rasterizer: a pixel centre exactly on an edge counts for both triangles (no top-left rule)");
  app.add_flag("!--affine", o.render.perspective_correct,
               "rasterizer: affine (screen-space) interpolation of uv and normals instead of perspective-correct");
  app.add_option("--accel", o.accel,
                 "raycaster acceleration: none (every primitive), sphere or box (one bound per object first), grid, "
                 "kdtree, bvh-median or bvh (binned SAH, the default)");
  app.add_option("--raster-traversal", o.raster_traversal,
                 "rasterizer pixel traversal: screen (every pixel), bbox, tiles (the default) or hierarchical");
  app.add_option("--depth-format", o.depth_format,
                 "rasterizer depth buffer: eye (double eye depth), float, reversed (reversed float z) or int24");
  app.add_option("--slip", o.slip,
                 "the slide's slips, in the naive loops: none, last-hit (raytrace-naive never updates closest) or "
                 "no-depth-write (raster-naive never writes depth)");
}

void resolve_common_options(CommonOptions& o) {
  // The choices by the option table every side shares (common/shading/option_settings.h).
  const std::pair<const char*, const std::string*> choices[] = {
      {"ray-triangle", &o.ray_triangle}, {"precision", &o.precision},         {"texture-filter", &o.texture_filter},
      {"edge-functions", &o.edge_functions}, {"depth-format", &o.depth_format}, {"accel", &o.accel},
      {"raster-traversal", &o.raster_traversal}, {"root-finder", &o.root_finder}, {"bound", &o.bound}, {"slip", &o.slip}};
  for (const auto& [key, value] : choices) apply_setting(o.render, {key, *value}, "--" + std::string(key) + " " + *value);
  if (o.shadow_offset.empty())
    o.render.shadow_offset = o.epsilon_given ? ShadowOffset::Epsilon : ShadowOffset::Bound;
  else
    apply_setting(o.render, {"shadow-offset", o.shadow_offset}, "--shadow-offset " + o.shadow_offset);
  // The numbers (--threads, --spp, ...) were checked on their text as the command line was parsed.
}

void add_side_options(CLI::App& app, SideSettings& sides) {
  std::string keys;
  for (std::string_view k : setting_keys()) keys += (keys.empty() ? "" : ", ") + std::string(k);
  app.add_option("--left-set", sides.left,
                 "KEY=VALUE: a renderer option for the left side alone (repeatable; the keys: " + keys + ")")
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--right-set", sides.right, "KEY=VALUE: a renderer option for the right side alone (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
}

std::array<RenderOptions, 2> side_options(const RenderOptions& shared, const SideSettings& sides) {
  std::array<RenderOptions, 2> out = {shared, shared};
  apply_settings(out[0], sides.left, "--left-set");
  apply_settings(out[1], sides.right, "--right-set");
  return out;
}

std::pair<int, int> parse_size(const std::string& text, const std::string& option, const MemoryBudget& budget) {
  // "WxH": two decimal integers (a sign allowed, to say "negative" rather than "not a size").
  size_t x = text.find_first_of("xX");
  auto number = [&](std::string_view part, long long& value) {
    if (part.empty() || part.size() > 18) return false;
    size_t i = (part[0] == '-' || part[0] == '+') ? 1 : 0;
    if (i == part.size()) return false;
    for (size_t k = i; k < part.size(); ++k)
      if (part[k] < '0' || part[k] > '9') return false;
    auto [end, ec] = std::from_chars(part.data() + (part[0] == '+'), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size();
  };
  long long w = 0, h = 0;
  std::string_view all(text);
  if (x == std::string::npos || !number(all.substr(0, x), w) || !number(all.substr(x + 1), h)) {
    bool huge =
        x != std::string::npos && text.size() > 20 && text.find_first_not_of("0123456789xX") == std::string::npos;
    throw InputError(option + " " + text +
                     (huge ? ": a side has more digits than any image could" : ": expected WxH, e.g. 1024x768"));
  }
  if (std::string problem = frame_size_problem(w, h, budget); !problem.empty())
    throw InputError(option + " " + text + ": " + problem);
  return {int(w), int(h)};
}

Scene load_scene_for(const std::string& path, const std::string& size, double& load_s, const MemoryBudget& budget) {
  // --size is checked before the scene is loaded: a bad size costs nothing, even for a large mesh.
  std::pair<int, int> wh = size.empty() ? std::pair<int, int>{0, 0} : parse_size(size, "--size", budget);
  auto start = std::chrono::steady_clock::now();
  Scene scene = path.empty() ? default_scene() : load_scene(path, budget);
  load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!size.empty()) resize_camera(scene, wh.first, wh.second);
  for (const std::string& w : scene.warnings) std::cerr << one_line("warning: " + w) << "\n";
  if (scene.degenerate_triangles > 0)
    std::cerr << "warning: " << scene.degenerate_triangles << " zero-area triangle(s) skipped\n";
  return scene;
}

void progress(const std::string& message) {
  if (isatty(STDERR_FILENO)) std::cerr << one_line(message) << "\n";
}

nlohmann::json finite_json(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

nlohmann::json cost_json(const CostMap& cost) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < kCostKinds; ++k) {
    const CountPerPixel& counts = cost.per_pixel[size_t(k)];
    if (counts.empty()) continue;
    CostFigures f = cost_figures(counts);
    j[std::string(kCostKindNames[size_t(k)])] = {{"mean", f.mean}, {"p99", f.p99}, {"max", f.max}, {"total", f.total}};
  }
  // Every kind added up per pixel: what {left,right}_cost.png and the viewer's cost view show.
  if (cost.recorded()) {
    const CostFigures all = cost_figures(total_cost(cost));
    j["all_kinds"] = {{"mean", all.mean}, {"p99", all.p99}, {"max", all.max}, {"total", all.total}};
  }
  const Counters& e = cost.elsewhere;
  j["elsewhere"] = {{"intersection_tests", e.intersection_tests},
                    {"depth_tests", e.depth_tests_passed + e.depth_tests_failed},
                    {"bvh_nodes_visited", e.bvh_nodes_visited},
                    {"block_tests", e.block_tests}};
  return j;
}

nlohmann::json run_json(const RenderRun& run) {
  const Counters& k = run.frame.counters;
  nlohmann::json j = {
      {"renderer", run.renderer},
      {"time_s", run.time_s},
      {"covered", run.frame.covered_count()},
      {"counters",
       {{"intersection_tests", k.intersection_tests},
        {"depth_tests_passed", k.depth_tests_passed},
        {"depth_tests_failed", k.depth_tests_failed},
        {"shadow_rays", k.shadow_rays},
        {"bvh_nodes_visited", k.bvh_nodes_visited},
        {"triangles_setup", k.triangles_setup},
        {"triangles_culled", k.triangles_culled},
        {"block_tests", k.block_tests}}},
  };
  nlohmann::json stages = nlohmann::json::array();
  for (const StageTime& t : run.frame.stages) stages.push_back({{"name", t.name}, {"seconds", t.seconds}});
  j["stages"] = stages;
  if (!run.notes.empty()) j["notes"] = run.notes;
  if (run.frame.cost.recorded()) j["cost"] = cost_json(run.frame.cost);
  return j;
}

nlohmann::json run_json(const RenderRun& run, const RenderOptions& side, const RenderOptions& shared) {
  nlohmann::json j = run_json(run);
  j["settings"] = settings_that_differ(side, shared);
  return j;
}

std::string stages_words(const StageTimes& stages) {
  std::string words;
  for (const StageTime& t : stages) {
    char ms[32];
    std::snprintf(ms, sizeof ms, " %.1f ms", 1e3 * t.seconds);
    words += (words.empty() ? "" : " · ") + t.name + ms;
  }
  return words;
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

}  // namespace rastray::cli
