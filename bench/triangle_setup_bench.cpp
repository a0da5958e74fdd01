// The rasterizer's triangle set-up (eye space, near clip, projection, edge set-up, top-left ties, box), ns per
// triangle on a 1e5-triangle sphere at 1024x1024; and the whole visibility pass (set-up, binning, pixels).
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "common/shading/drawn_triangles.h"
#include "raster/triangle_setup.h"
#include "raster/zbuffer.h"

namespace rastray {
namespace {

struct SetupInput {
  Scene scene = bench::sphere_mesh(100000);
  CameraFrame cam{scene.camera};
  std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, RenderOptions{});
};
const SetupInput& input() {
  static const SetupInput in;
  return in;
}

void BM_TriangleSetup(benchmark::State& state) {
  const SetupInput& in = input();
  raster::ScreenTriangle out[2];
  size_t made = 0;
  for (auto _ : state)
    for (uint32_t i = 0; i < in.triangles.size(); ++i) {
      made += raster::setup_triangle(in.triangles[i], i, in.cam, out);
      benchmark::DoNotOptimize(out);
    }
  state.counters["ns_per_triangle"] = benchmark::Counter(double(state.iterations()) * double(in.triangles.size()),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["screen_per_triangle"] = double(made) / double(state.iterations() * in.triangles.size());
}
BENCHMARK(BM_TriangleSetup)->Unit(benchmark::kMillisecond);

void BM_Rasterize(benchmark::State& state) {
  const SetupInput& in = input();
  for (auto _ : state) {
    Counters counters;
    raster::VisibilityBuffer vb = raster::rasterize({in.triangles, in.cam, int(state.range(0))}, counters);
    benchmark::DoNotOptimize(vb.depth.data());
  }
}
BENCHMARK(BM_Rasterize)->ArgNames({"threads"})->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rastray
