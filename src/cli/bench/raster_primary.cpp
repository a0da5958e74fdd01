#include "cli/bench/raster_primary.h"

#include <algorithm>

#include "cli/bench/rays.h"
#include "cli/cli_common.h"
#include "common/shading/drawn_triangles.h"
#include "raster/raster.h"
#include "raytrace/bvh.h"

namespace rastray::bench {

namespace {
// Our raycaster's primary rays (the "primary" row's loop), timed here when that row was not run.
Stats raytrace_primary(const Scene& scene, const SuiteOptions& o, int threads) {
  const RenderOptions& r = o.render;
  const geometry::RayTriangleTest test{r.ray_triangle, r.precision, r.roots};
  raytrace::Bvh bvh(scene, threads);
  std::vector<PaddedCounters> counters(static_cast<size_t>(threads));
  std::vector<uint32_t> prim;
  auto closest = [&](const geometry::Ray& ray, double t0, double t1, int w) {
    auto h = bvh.closest(ray, t0, t1, test, counters[size_t(w)].counters);
    return h ? h->prim : kNoPrim;
  };
  return measure(o.warmup, o.runs, [&] { primary_visibility(scene, threads, prim, closest); });
}
}  // namespace

void raster_primary_row(const Scene& scene, const SuiteOptions& o, SceneBench& out) {
  cli::progress("bench: raster primary pass");
  const RenderOptions& r = o.render;
  const int threads = resolve_threads(r.threads);
  Row row{"raster-primary",
          "raster primary pass (visibility)",
          "raster set-up + z-buffer",
          {},
          {},
          "raytrace primary rays (ours)",
          {},
          {},
          "",
          ""};
  size_t covered = 0;
  // What render_fast does before its shadow maps: the triangles set up (spheres tessellated), then the camera
  // pass, with the same rules and traversal.
  auto pass = [&](int n) {
    RenderOptions one = r;
    one.threads = n;
    covered = raster::primary_pass(scene, one);
  };
  row.ours_time = measure(o.warmup, o.runs, [&] { pass(threads); });
  if (o.one_thread && threads > 1) row.ours_1t = measure(o.warmup, o.runs, [&] { pass(1); });
  auto primary = std::find_if(out.rows.begin(), out.rows.end(), [](const Row& x) { return x.loop == "primary"; });
  row.peer_time = primary != out.rows.end() ? primary->ours_time : raytrace_primary(scene, o, threads);
  if (primary != out.rows.end()) row.peer_1t = primary->ours_1t;
  row.peer_note = "the raycaster's primary rays (closest hit, BVH built beforehand, not timed)";
  row.note = "no shadow maps, no shading; " + std::to_string(covered) +
             " pixels covered; ratio = raster primary pass / raytrace primary rays";
  out.rows.push_back(row);
}

}  // namespace rastray::bench
