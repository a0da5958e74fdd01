// 3D triangle-triangle, ns per pair: the exact test (Guigue-Devillers signs on exact orient3d) and Moller's
// with the interval ends in double, on 4096 seeded pairs of random triangles in [-1, 1]^3 (28 % of them meet).
// Put next to the wrong-answer counts of tests/common/geometry/triangle3d_test.cpp.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "common/geometry/triangle3d.h"

namespace rastray {
namespace {

constexpr int kPairs = 4096;

const std::vector<glm::dvec3>& points() {  // pair i is points i .. i + 5
  static const std::vector<glm::dvec3> p = [] {
    std::mt19937_64 gen(113);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<glm::dvec3> v(kPairs + 6);
    for (auto& q : v) q = {u(gen), u(gen), u(gen)};
    return v;
  }();
  return p;
}

template <class F>
void time_pairs(benchmark::State& state, F f) {
  const glm::dvec3* p = points().data();
  int meet = 0;
  for (auto _ : state)
    for (int i = 0; i < kPairs; ++i) meet += f(p + i);
  state.counters["ns_per_pair"] = benchmark::Counter(double(state.iterations()) * kPairs,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["meet_share"] = double(meet) / (double(state.iterations()) * kPairs);
}

void BM_TriTri3dExact(benchmark::State& s) {
  time_pairs(s,
             [](const glm::dvec3* p) { return geometry::triangles_intersect_3d(p[0], p[1], p[2], p[3], p[4], p[5]); });
}
void BM_TriTri3dMollerDouble(benchmark::State& s) {
  time_pairs(s, [](const glm::dvec3* p) {
    return geometry::triangles_intersect_3d_moller(p[0], p[1], p[2], p[3], p[4], p[5]);
  });
}
BENCHMARK(BM_TriTri3dExact);
BENCHMARK(BM_TriTri3dMollerDouble);

}  // namespace
}  // namespace rastray
