// render() against the same loop run as a cursor to the end, one thread each, per loop. render() runs the
// loop bodies the cursors share with no per-step bookkeeping; the cursor pays for its state machine.
#include <benchmark/benchmark.h>

#include <memory>

#include "common/scene/load/scene_loader.h"
#include "raster/raster_cursors.h"
#include "raytrace/raytrace_cursors.h"
#include "renderers/renderers.h"

namespace rastray {
namespace {

const char* const kLoops[] = {"raster", "raster-naive", "raytrace", "raytrace-naive"};

// The default scene, smaller for the naive loops (they test every primitive at every pixel).
Scene bench_scene(const std::string& loop) {
  Scene s = default_scene();
  bool naive = loop.find("naive") != std::string::npos;
  resize_camera(s, naive ? 64 : 320, naive ? 48 : 240);
  return s;
}

std::unique_ptr<LoopCursor> cursor_for(const std::string& loop, const Scene& scene, const RenderOptions& options) {
  if (loop == "raster") return raster::make_fast_cursor(scene, options);
  if (loop == "raster-naive") return raster::make_naive_cursor(scene, options);
  if (loop == "raytrace") return raytrace::make_fast_cursor(scene, options);
  return raytrace::make_naive_cursor(scene, options);
}

void BM_Render(benchmark::State& state) {
  std::string loop = kLoops[state.range(0)];
  Scene scene = bench_scene(loop);
  RenderOptions options;
  options.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(render_with(loop, scene, options).frame.color.data());
  state.SetLabel(loop);
}
BENCHMARK(BM_Render)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_CursorToEnd(benchmark::State& state) {
  std::string loop = kLoops[state.range(0)];
  Scene scene = bench_scene(loop);
  RenderOptions options;
  options.threads = 1;
  for (auto _ : state) {
    auto cursor = cursor_for(loop, scene, options);  // set-up (BVH, triangle set-up) is part of render() too
    cursor->advance(StepUnit::End);
    benchmark::DoNotOptimize(cursor->frame().color.data());
  }
  state.SetLabel(loop);
}
BENCHMARK(BM_CursorToEnd)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// The cursor one outer step at a time, as a viewer would drive it: the cost of stepping.
void BM_CursorByOuterSteps(benchmark::State& state) {
  std::string loop = kLoops[state.range(0)];
  Scene scene = bench_scene(loop);
  RenderOptions options;
  options.threads = 1;
  for (auto _ : state) {
    auto cursor = cursor_for(loop, scene, options);
    while (cursor->advance(StepUnit::Outer)) {}
    benchmark::DoNotOptimize(cursor->frame().color.data());
  }
  state.SetLabel(loop);
}
BENCHMARK(BM_CursorByOuterSteps)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rastray
