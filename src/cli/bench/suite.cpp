#include "cli/bench/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/bench/packet_rows.h"
#include "cli/bench/raster_primary.h"
#include "cli/bench/rays.h"
#include "cli/cli_common.h"
#include "cli/peers/embree_peer.h"
#include "common/scene/load/scene_loader.h"
#include "raytrace/bvh.h"
#include "renderers/renderers.h"

namespace rastray::bench {

bool SuiteOptions::wants(const std::string& loop) const {
  return loops.empty() || std::find(loops.begin(), loops.end(), loop) != loops.end();
}

std::optional<double> Row::ratio() const {
  if (!peer_time || !(peer_time->median > 0)) return std::nullopt;
  return ours_time.median / peer_time->median;
}

std::optional<double> Row::speedup() const {
  if (!ours_1t || !(ours_time.median > 0)) return std::nullopt;
  return ours_1t->median / ours_time.median;
}

namespace {

std::string count_text(double n) {
  char buf[32];
  if (n >= 1e6)
    std::snprintf(buf, sizeof buf, "%.2fM", n / 1e6);
  else if (n >= 1e3)
    std::snprintf(buf, sizeof buf, "%.1fk", n / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.0f", n);
  return buf;
}

// The renderer's own time (time_s) of one frame.
double frame_seconds(const std::string& renderer, const Scene& scene, const RenderOptions& options) {
  return render_with(renderer, scene, options).time_s;
}

// What the ray rows share: the scene and options, the worker count and ray-triangle test, Embree's device and
// scene (when built; else why not), our BVH (built by the build row) and per-worker counters.
struct RayBench {
  const Scene& scene;
  const SuiteOptions& o;
  int threads;
  geometry::RayTriangleTest test;
  std::string embree_note;
  std::unique_ptr<peers::EmbreeDevice> device;
  std::unique_ptr<raytrace::Bvh> bvh;
  std::unique_ptr<peers::EmbreeScene> embree;
  std::vector<PaddedCounters> counters;
};

// BVH build against Embree's scene commit (copying the vertices in and building its BVH); leaves both built in b.
Row build_row(RayBench& b) {
  const SuiteOptions& o = b.o;
  const Scene& scene = b.scene;
  const int threads = b.threads;
  cli::progress("bench: BVH build");
  Row build{"build", "BVH build", "binned SAH", {}, {}, "embree rtcCommitScene", {}, {}, b.embree_note, ""};
  build.ours_time = measure(o.warmup, o.runs, [&] { raytrace::Bvh bvh(scene, threads); });
  if (o.one_thread && threads > 1) build.ours_1t = measure(o.warmup, o.runs, [&] { raytrace::Bvh bvh(scene, 1); });
  if (b.device) build.peer_time = measure(o.warmup, o.runs, [&] { peers::EmbreeScene s(*b.device, scene); });
  if (b.device && o.one_thread && threads > 1) {
    peers::EmbreeDevice one(1);
    build.peer_1t = measure(o.warmup, o.runs, [&] { peers::EmbreeScene s(one, scene); });
  }
  b.bvh = std::make_unique<raytrace::Bvh>(scene, threads);
  build.note = std::to_string(b.bvh->nodes().size()) + " nodes, depth " + std::to_string(b.bvh->depth());
  if (b.device) b.embree = std::make_unique<peers::EmbreeScene>(*b.device, scene);
  return build;
}

// The primary rays again on the teaching path (binary tree, scalar, intersect_primitive): what the wide path buys.
// Beside the wide path's primitives and Embree's time for the same rays.
void scalar_row(RayBench& b, const std::vector<uint32_t>& ours_prim, std::optional<Stats> peer_time, SceneBench& out) {
  const raytrace::Bvh& bvh = *b.bvh;
  if (!bvh.uses_wide_path(b.test) || !b.o.wants("primary-scalar")) return;
  Row scalar{"primary-scalar",
             "primary rays, scalar teaching path",
             "raytrace BVH scalar",
             {},
             {},
             "embree rtcIntersect1",
             {},
             {},
             b.embree_note,
             ""};
  auto scalar_closest = [&](const geometry::Ray& ray, double t0, double t1, int w) {
    auto h = bvh.closest_scalar(ray, t0, t1, b.test, b.counters[size_t(w)].counters);
    return h ? h->prim : kNoPrim;
  };
  std::vector<uint32_t> scalar_prim;
  scalar.ours_time =
      measure(b.o.warmup, b.o.runs, [&] { primary_visibility(b.scene, b.threads, scalar_prim, scalar_closest); });
  if (peer_time) scalar.peer_time = peer_time;
  scalar.note = scalar_prim == ours_prim ? "the same primitive at every pixel as the wide path"
                                         : "DIFFERS from the wide path (a bug: the two paths must agree)";
  out.rows.push_back(scalar);
}

// Primary visibility: one closest-hit query per pixel, no shading; then the same on the scalar path.
void primary_rows(RayBench& b, SceneBench& out) {
  const SuiteOptions& o = b.o;
  const Scene& scene = b.scene;
  const int threads = b.threads;
  const raytrace::Bvh& bvh = *b.bvh;
  cli::progress("bench: primary rays");
  const size_t pixels = size_t(scene.camera.width) * scene.camera.height;
  std::vector<uint32_t> ours_prim, peer_prim;
  auto ours_closest = [&](const geometry::Ray& ray, double t0, double t1, int w) {
    auto h = bvh.closest(ray, t0, t1, b.test, b.counters[size_t(w)].counters);
    return h ? h->prim : kNoPrim;
  };
  auto peer_closest = [&](const geometry::Ray& ray, double t0, double t1, int) {
    return b.embree->intersect(ray, t0, t1);
  };
  Row primary{
      "primary", "primary rays (closest hit)", "raytrace BVH", {}, {}, "embree rtcIntersect1", {}, {}, b.embree_note,
      ""};
  primary.ours_time = measure(o.warmup, o.runs, [&] { primary_visibility(scene, threads, ours_prim, ours_closest); });
  if (o.one_thread && threads > 1)
    primary.ours_1t = measure(o.warmup, o.runs, [&] { primary_visibility(scene, 1, ours_prim, ours_closest); });
  size_t covered = pixels - size_t(std::count(ours_prim.begin(), ours_prim.end(), kNoPrim));
  primary.note = count_text(double(pixels)) + " rays, " + count_text(double(covered)) + " hit";
  if (b.embree) {
    primary.peer_time = measure(o.warmup, o.runs, [&] { primary_visibility(scene, threads, peer_prim, peer_closest); });
    if (o.one_thread && threads > 1)
      primary.peer_1t = measure(o.warmup, o.runs, [&] { primary_visibility(scene, 1, peer_prim, peer_closest); });
    size_t differ = 0;
    for (size_t i = 0; i < pixels; ++i) differ += ours_prim[i] != peer_prim[i];
    char buf[96];
    std::snprintf(buf, sizeof buf, "; %zu pixels (%.4f%%) see another primitive in Embree", differ,
                  100.0 * double(differ) / double(std::max<size_t>(covered, 1)));
    primary.note += buf;
  }
  out.rows.push_back(primary);
  scalar_row(b, ours_prim, primary.peer_time, out);
  packet_rows({scene, o, threads, b.test, bvh, b.embree.get(), b.embree_note, b.counters}, ours_prim, out);
}

// Shadow rays of the visible points, any-hit queries.
void shadow_row(RayBench& b, SceneBench& out) {
  const SuiteOptions& o = b.o;
  const int threads = b.threads;
  const raytrace::Bvh& bvh = *b.bvh;
  std::vector<ShadowRay> shadow = visible_shadow_rays(b.scene, bvh, o.render);
  if (shadow.empty()) {
    out.notes.push_back("no shadow rays: the scene has no shadow-casting light, or no visible point faces one");
    return;
  }
  cli::progress("bench: shadow rays");
  Row row{"shadow", "shadow rays (any hit)", "raytrace BVH", {}, {}, "embree rtcOccluded1", {}, {}, b.embree_note, ""};
  size_t ours_blocked = 0, peer_blocked = 0;
  auto ours_any = [&](const geometry::Ray& ray, double t0, double t1, int w) {
    return bvh.occluded(ray, t0, t1, b.test, b.counters[size_t(w)].counters);
  };
  auto peer_any = [&](const geometry::Ray& ray, double t0, double t1, int) { return b.embree->occluded(ray, t0, t1); };
  row.ours_time = measure(o.warmup, o.runs, [&] { ours_blocked = count_occluded(shadow, threads, ours_any); });
  if (o.one_thread && threads > 1)
    row.ours_1t = measure(o.warmup, o.runs, [&] { count_occluded(shadow, 1, ours_any); });
  row.note = count_text(double(shadow.size())) + " rays, " + count_text(double(ours_blocked)) + " occluded";
  if (b.embree) {
    row.peer_time = measure(o.warmup, o.runs, [&] { peer_blocked = count_occluded(shadow, threads, peer_any); });
    if (o.one_thread && threads > 1)
      row.peer_1t = measure(o.warmup, o.runs, [&] { count_occluded(shadow, 1, peer_any); });
    row.note += " (Embree: " + count_text(double(peer_blocked)) + ")";
  }
  out.rows.push_back(row);
}

// The rows that time rays: our BVH and, when built, Embree's.
void ray_rows(const Scene& scene, const SuiteOptions& o, SceneBench& out) {
  const RenderOptions& r = o.render;
  const int threads = resolve_threads(r.threads);
  RayBench b{scene, o, threads, geometry::RayTriangleTest{r.ray_triangle, r.precision, r.roots}, {}, {}, {}, {}, {}};
  if (peers::embree_available())
    b.device = std::make_unique<peers::EmbreeDevice>(threads);
  else
    b.embree_note = peers::embree_version();
  out.rows.push_back(build_row(b));
  b.counters.resize(size_t(threads));
  primary_rows(b, out);
  shadow_row(b, out);
}

// The full frames: our two fast loops, the rasterizer beside GL (Mesa llvmpipe).
void frame_rows(const Scene& scene, const SuiteOptions& o, SceneBench& out) {
  RenderOptions one = o.render;
  one.threads = 1;
  cli::progress("bench: raster frame");
  Row raster{"raster", "raster frame (shaded)", "raster", {}, {}, "gl (Mesa llvmpipe)", {}, {}, "", ""};
  raster.ours_time = measure_reported(o.warmup, o.runs, [&] { return frame_seconds("raster", scene, o.render); });
  if (o.one_thread && resolve_threads(o.render.threads) > 1)
    raster.ours_1t = measure_reported(o.warmup, o.runs, [&] { return frame_seconds("raster", scene, one); });
  if (is_renderer("gl")) {
    cli::progress("bench: gl frame");
    try {
      raster.peer_time = measure_reported(o.warmup, o.runs, [&] { return gl_frame_seconds(scene, o.render); });
      raster.peer_note =
          "steady state: shadow maps + main pass + read back, without the per-call context, upload and "
          "shader compile; LP_NUM_THREADS = " +
          std::to_string(resolve_threads(o.render.threads));
    } catch (const std::exception& e) {
      raster.peer_note = std::string("gl unavailable: ") + e.what();
    }
  } else {
    raster.peer_note = "gl unavailable: this build has no GL reference renderer";
  }
  out.rows.push_back(raster);

  cli::progress("bench: raytrace frame");
  Row raytrace{"raytrace", "raytrace frame (build + shaded)", "raytrace", {}, {}, "", {}, {}, "", ""};
  raytrace.ours_time = measure_reported(o.warmup, o.runs, [&] { return frame_seconds("raytrace", scene, o.render); });
  if (o.one_thread && resolve_threads(o.render.threads) > 1)
    raytrace.ours_1t = measure_reported(o.warmup, o.runs, [&] { return frame_seconds("raytrace", scene, one); });
  out.rows.push_back(raytrace);
}

// The two naive loops at a size where triangles x pixels stays under the budget, beside the fast loop of
// the same order at that size: what the acceleration buys.
void naive_rows(const Scene& scene, const SuiteOptions& o, SceneBench& out) {
  double prims = double(std::max<size_t>(scene.primitive_count(), 1));
  double pixels = double(scene.camera.width) * scene.camera.height;
  double scale = std::min(1.0, std::sqrt(o.naive_budget / (prims * pixels)));
  int w = int(scene.camera.width * scale), h = int(scene.camera.height * scale);
  if (w < 16 || h < 16) {
    out.notes.push_back("naive loops skipped: " + count_text(prims) +
                        " primitives would leave an image under 16x16 "
                        "within the budget of " +
                        count_text(o.naive_budget) + " triangle-pixel tests");
    return;
  }
  Scene small = scene;
  resize_camera(small, w, h);
  std::string size = std::to_string(w) + "x" + std::to_string(h);
  int runs = std::min(o.runs, 3);
  for (std::string loop : {"raster", "raytrace"}) {
    cli::progress("bench: " + loop + "-naive");
    Row row{loop + "-naive",
            loop + "-naive frame at " + size,
            loop + "-naive",
            {},
            {},
            loop + " (ours, fast) at " + size,
            {},
            {},
            "",
            ""};
    row.ours_time = measure_reported(0, runs, [&] { return frame_seconds(loop + "-naive", small, o.render); });
    row.peer_time = measure_reported(o.warmup, runs, [&] { return frame_seconds(loop, small, o.render); });
    row.note =
        "ratio = naive / fast: what " + std::string(loop == "raster" ? "tiles and edge functions buy" : "the BVH buys");
    out.rows.push_back(row);
  }
}

}  // namespace

double gl_frame_seconds(const Scene& scene, const RenderOptions& options) {
  RenderRun run = render_with("gl", scene, options);
  for (const std::string& note : run.notes) {
    double setup = 0, maps = 0, main = 0, read = 0;
    if (std::sscanf(
            note.c_str(),
            "time: context, upload and shader compile %lf s, shadow maps %lf s, main pass %lf s, read back %lf s",
            &setup, &maps, &main, &read) == 4)
      return maps + main + read;
  }
  return run.time_s;
}

SceneBench bench_scene(const std::string& name, const Scene& scene, const SuiteOptions& options) {
  SceneBench out;
  out.scene = name;
  out.triangles = scene.triangles.size();
  out.spheres = scene.spheres.size();
  out.width = scene.camera.width;
  out.height = scene.camera.height;
  out.threads = resolve_threads(options.render.threads);
  if (options.wants("build") || options.wants("primary") || options.wants("primary-packets") ||
      options.wants("primary-packets16") || options.wants("shadow"))
    ray_rows(scene, options, out);
  if (options.wants("raster") || options.wants("raytrace")) frame_rows(scene, options, out);
  if (options.wants("raster-primary")) raster_primary_row(scene, options, out);
  if (options.naive_budget > 0 && (options.wants("raster-naive") || options.wants("raytrace-naive")))
    naive_rows(scene, options, out);
  std::vector<Row> kept;
  for (Row& r : out.rows)
    if (options.wants(r.loop)) kept.push_back(std::move(r));
  out.rows = std::move(kept);
  return out;
}

}  // namespace rastray::bench
