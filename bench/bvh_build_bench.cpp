// BVH build (binned SAH, bvh_build.cpp) on UV spheres of 1e3..1e6 triangles with 1 and 2 threads, and the
// collapse to the 4-wide tree; items are triangles, so the rate reads as triangles per second.
#include <benchmark/benchmark.h>

#include <map>

#include "bench_scenes.h"
#include "raytrace/bvh.h"
#include "raytrace/wide_bvh.h"

namespace rastray {
namespace {

const Scene& sphere(size_t triangles) {
  static std::map<size_t, Scene> cache;
  auto it = cache.find(triangles);
  if (it == cache.end()) it = cache.emplace(triangles, bench::sphere_mesh(triangles)).first;
  return it->second;
}

void BM_BvhBuild(benchmark::State& state) {
  const Scene& scene = sphere(size_t(state.range(0)));
  std::vector<raytrace::BvhNode> nodes;
  std::vector<uint32_t> prims;
  for (auto _ : state) benchmark::DoNotOptimize(raytrace::build_bvh(scene, int(state.range(1)), nodes, prims));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(scene.triangles.size()));
  state.counters["nodes"] = double(nodes.size());
}
BENCHMARK(BM_BvhBuild)
    ->ArgNames({"triangles", "threads"})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Args({100000, 1})
    ->Args({1000000, 1})
    ->Args({100000, 2})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);

void BM_BvhCollapse(benchmark::State& state) {
  if (!raytrace::WideBvh::supported()) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  const Scene& scene = sphere(size_t(state.range(0)));
  std::vector<raytrace::BvhNode> nodes;
  std::vector<uint32_t> prims;
  raytrace::build_bvh(scene, 2, nodes, prims);
  for (auto _ : state) {
    raytrace::WideBvh wide(scene, nodes, prims, int(state.range(1)));
    benchmark::DoNotOptimize(wide.nodes().data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(scene.triangles.size()));
}
BENCHMARK(BM_BvhCollapse)
    ->ArgNames({"triangles", "threads"})
    ->Args({100000, 1})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rastray
