// orient2d / orient3d, ns per call: plain double, filtered (the library's default: Shewchuk's error bound,
// then exact only when the sign is in doubt), the exact expansion path alone, and exact rationals (orient3d),
// on random points of [-1, 1]^3, far from degeneracy, so the filter almost never falls back.
// Put next to the wrong-sign figures of tests/common/geometry/predicates_test.cpp.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>
#ifdef RASTRAY_HAVE_GMP
#include <boost/multiprecision/gmp.hpp>
#else
#include <boost/multiprecision/cpp_int.hpp>
#endif

#include "common/geometry/predicates.h"

namespace rastray {
namespace {
using namespace geometry;
#ifdef RASTRAY_HAVE_GMP
using Rational = boost::multiprecision::mpq_rational;  // every double converts exactly
#else
using Rational = boost::multiprecision::cpp_rational;
#endif

constexpr int kCalls = 1 << 14;

const std::vector<glm::dvec3>& points() {  // kCalls + 3 seeded points: call i uses points i .. i + 3
  static const std::vector<glm::dvec3> p = [] {
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<glm::dvec3> v(kCalls + 3);
    for (auto& q : v) q = {u(gen), u(gen), u(gen)};
    return v;
  }();
  return p;
}

// The orientation determinant in rationals, straight from its definition (the tests' reference).
int orient3d_rational(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  using Q = Rational;
  Q adx = Q(a.x) - Q(d.x), ady = Q(a.y) - Q(d.y), adz = Q(a.z) - Q(d.z);
  Q bdx = Q(b.x) - Q(d.x), bdy = Q(b.y) - Q(d.y), bdz = Q(b.z) - Q(d.z);
  Q cdx = Q(c.x) - Q(d.x), cdy = Q(c.y) - Q(d.y), cdz = Q(c.z) - Q(d.z);
  Q det = adx * (bdy * cdz - bdz * cdy) - ady * (bdx * cdz - bdz * cdx) + adz * (bdx * cdy - bdy * cdx);
  return det.sign();
}

int sign(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }
glm::dvec2 xy(const glm::dvec3& p) { return glm::dvec2(p); }

// Calls f(points, i) for every i, and reports ns per call.
template <class F>
void time_calls(benchmark::State& state, F f) {
  const glm::dvec3* p = points().data();
  for (auto _ : state)
    for (int i = 0; i < kCalls; ++i) benchmark::DoNotOptimize(f(p + i));
  state.counters["ns_per_call"] = benchmark::Counter(double(state.iterations()) * kCalls,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Orient2dPlain(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return sign(orient2d_naive(xy(p[0]), xy(p[1]), xy(p[2]))); });
}
void BM_Orient2dFiltered(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return orient2d(xy(p[0]), xy(p[1]), xy(p[2])); });
}
void BM_Orient2dExactPath(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return orient2d_exact(xy(p[0]), xy(p[1]), xy(p[2])); });
}
void BM_Orient3dPlain(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return sign(orient3d_naive(p[0], p[1], p[2], p[3])); });
}
void BM_Orient3dFiltered(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return orient3d(p[0], p[1], p[2], p[3]); });
}
void BM_Orient3dExactPath(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return orient3d_exact(p[0], p[1], p[2], p[3]); });
}
void BM_Orient3dRational(benchmark::State& s) {
  time_calls(s, [](const glm::dvec3* p) { return orient3d_rational(p[0], p[1], p[2], p[3]); });
}
BENCHMARK(BM_Orient2dPlain);
BENCHMARK(BM_Orient2dFiltered);
BENCHMARK(BM_Orient2dExactPath);
BENCHMARK(BM_Orient3dPlain);
BENCHMARK(BM_Orient3dFiltered);
BENCHMARK(BM_Orient3dExactPath);
BENCHMARK(BM_Orient3dRational);

}  // namespace
}  // namespace rastray
