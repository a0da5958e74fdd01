// Ray-triangle tests: each method (planar, Moller-Trumbore, watertight) in float and in double, ns per test,
// over 4096 random pairs of which about an eighth hit; and the BVH's 4-wide AVX2 watertight test, ns per triangle.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "common/geometry/ray_triangle.h"
#include "raytrace/watertight4.h"
#include "raytrace/wide_bvh.h"

namespace rastray {
namespace {

const std::vector<bench::RayAndTriangle>& pairs() {
  static const std::vector<bench::RayAndTriangle> p = bench::random_pairs(4096);
  return p;
}

void BM_RayTriangle(benchmark::State& state) {
  geometry::RayTriangleTest test{RayTriangleMethod(state.range(0)), Precision(state.range(1))};
  const auto& p = pairs();
  size_t hits = 0;
  for (auto _ : state) {
    for (const auto& r : p) {
      auto h = test(r.ray, r.p0, r.p1, r.p2, 0.0, 1e30);
      hits += h.has_value();
      benchmark::DoNotOptimize(h);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(p.size()));
  state.counters["ns_per_test"] = benchmark::Counter(double(state.iterations()) * double(p.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["hit_share"] = double(hits) / double(state.iterations() * p.size());
}
// (method, precision): RayTriangleMethod {Watertight, MollerTrumbore, Planar} x Precision {Float, Double}.
BENCHMARK(BM_RayTriangle)
    ->ArgNames({"method", "precision"})
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({2, 1})
    ->Args({2, 0});

// The BVH's wide leaf test (watertight4.h): four triangles per call in AVX2 doubles, the same bits as the
// scalar watertight test in double. Each ray meets the block holding its own triangle and three others.
__attribute__((target("avx2"))) void wide_leaf_loop(benchmark::State& state,
                                                    const std::vector<raytrace::WideBvh::Leaf>& leaves) {
  const auto& p = pairs();
  size_t hits = 0;
  for (auto _ : state)
    for (size_t i = 0; i < p.size(); ++i) {
      raytrace::LaneResults lanes;
      raytrace::watertight4(leaves[i / 4], raytrace::WatertightRay(p[i].ray), 0.0, 1e30, lanes);
      hits += __builtin_popcount(unsigned(lanes.hit));
      benchmark::DoNotOptimize(lanes);
    }
  state.counters["ns_per_triangle"] = benchmark::Counter(4.0 * double(state.iterations()) * double(p.size()),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Watertight4(benchmark::State& state) {
  if (!raytrace::WideBvh::supported()) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  const auto& p = pairs();
  std::vector<raytrace::WideBvh::Leaf> leaves(p.size() / 4);
  for (size_t i = 0; i < p.size(); ++i) {
    raytrace::WideBvh::Leaf& leaf = leaves[i / 4];
    const glm::dvec3* v[3] = {&p[i].p0, &p[i].p1, &p[i].p2};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) leaf.p[k][a][i % 4] = float((*v[k])[a]);
    leaf.prim[i % 4] = uint32_t(i);
    leaf.count = 4;
  }
  wide_leaf_loop(state, leaves);
}
BENCHMARK(BM_Watertight4);

}  // namespace
}  // namespace rastray
