// `rastray bench` on one scene: each of our loops timed beside its industrial peer, in one process, on the
// same scene, camera, resolution and thread count (see docs/performance.md for what each row times).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cli/bench/stats.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::bench {

struct SuiteOptions {
  RenderOptions render;  // render.threads: the thread count of every timed run (0 = all cores)
  int warmup = 1;  // untimed runs before the timed ones
  int runs = 5;  // timed runs; the table shows their median, min and max
  bool one_thread = true;  // also time the fast loops (and the peers' queries) with one thread
  double naive_budget = 2e7;  // the naive loops run at a size where triangles x pixels stays under this
  std::vector<std::string> loops;  // only these rows (keys below); empty: all
  bool wants(const std::string& loop) const;
};

// One line of the table: our time, the peer's, and (optionally) both with one thread.
struct Row {
  std::string loop;  // key: build, primary, shadow, raster, raytrace, raster-primary, raster-naive, raytrace-naive
  std::string label;  // what is timed, for the table
  std::string ours;  // our implementation's name
  Stats ours_time;
  std::optional<Stats> ours_1t;
  std::string peer;  // the peer's name, empty when the row has none
  std::optional<Stats> peer_time;
  std::optional<Stats> peer_1t;
  std::string peer_note;  // why the peer is missing, or what its time includes
  std::string note;  // size, ray counts, agreement
  // ours / peer median: < 1 means ours is faster. Empty without a peer time.
  std::optional<double> ratio() const;
  // One thread / N threads, ours: the parallel speed-up.
  std::optional<double> speedup() const;
};

struct SceneBench {
  std::string scene;  // the name or path given
  size_t triangles = 0, spheres = 0;
  int width = 0, height = 0, threads = 0;
  std::vector<Row> rows;
  std::vector<std::string> notes;
};

// GL's steady-state frame: its shadow maps, main pass and read back, from the times the gl renderer notes;
// the context, upload and shader compile it does on every call (a steady-state application does them once)
// are left out. Falls back to the whole call (time_s) when the note is missing.
double gl_frame_seconds(const Scene& scene, const RenderOptions& options);

// Runs every row on `scene` (at its camera's size). Progress goes to stderr.
SceneBench bench_scene(const std::string& name, const Scene& scene, const SuiteOptions& options);

}  // namespace rastray::bench
