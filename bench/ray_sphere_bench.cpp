// Ray-sphere, ns per call: the library's compensated roots (ray_sphere_roots), the same formula in plain
// double (ray_sphere_roots_fast) and the textbook quadratic, for 4096 seeded rays from distance 100 aimed
// near a unit sphere: the price of the accuracy that tests/common/geometry/ray_sphere_test.cpp measures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/geometry/ray_sphere.h"

namespace rastray {
namespace {
using geometry::Ray;

const glm::dvec3 kCentre(0.1, 0.2, 0.3);

const std::vector<Ray>& rays() {
  static const std::vector<Ray> r = [] {
    std::mt19937_64 gen(83);
    std::uniform_real_distribution<double> u(-1, 1);
    auto unit = [&] {  // uniform on the sphere, by rejection from the cube
      glm::dvec3 v;
      do v = {u(gen), u(gen), u(gen)};
      while (glm::dot(v, v) > 1 || glm::dot(v, v) < 1e-4);
      return glm::normalize(v);
    };
    std::vector<Ray> v(4096);
    for (Ray& ray : v) {
      glm::dvec3 origin = unit() * 100.0;
      ray = Ray{origin, unit() - origin};
    }
    return v;
  }();
  return r;
}

// The textbook quadratic: a t^2 + b t + c = 0 with b = 2 f.d, and (-b - sqrt(b^2 - 4ac)) / 2a.
double near_root_textbook(const Ray& ray, const glm::dvec3& c, double r) {
  glm::dvec3 f = ray.origin - c;
  double a = glm::dot(ray.dir, ray.dir), b = 2 * glm::dot(f, ray.dir), cc = glm::dot(f, f) - r * r;
  return (-b - std::sqrt(b * b - 4 * a * cc)) / (2 * a);
}

template <class F>
void time_rays(benchmark::State& state, F f) {
  const auto& all = rays();
  for (auto _ : state)
    for (const Ray& r : all) benchmark::DoNotOptimize(f(r));
  state.counters["ns_per_call"] = benchmark::Counter(double(state.iterations()) * double(all.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_RaySphereCompensated(benchmark::State& s) {
  time_rays(s, [](const Ray& r) {
    auto h = geometry::ray_sphere_roots(r, kCentre, 1.0);
    return h ? h->x : 0.0;
  });
}
void BM_RaySpherePlainHearnBaker(benchmark::State& s) {
  time_rays(s, [](const Ray& r) {
    auto h = geometry::ray_sphere_roots_fast(r, kCentre, 1.0);
    return h ? h->x : 0.0;
  });
}
void BM_RaySphereTextbook(benchmark::State& s) {
  time_rays(s, [](const Ray& r) { return near_root_textbook(r, kCentre, 1.0); });
}
BENCHMARK(BM_RaySphereCompensated);
BENCHMARK(BM_RaySpherePlainHearnBaker);
BENCHMARK(BM_RaySphereTextbook);

}  // namespace
}  // namespace rastray
