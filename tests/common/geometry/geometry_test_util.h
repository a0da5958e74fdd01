// Shared by the geometry tests: seeded random inputs, ulp distances, the RASTRAY_LONG switch, and the
// references: exact rationals (GMP's mpq through Boost.Multiprecision when GMP is there, else
// Boost's own cpp_rational) and a 50-digit binary float (header-only, fixed size: no allocation).
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include <boost/multiprecision/cpp_bin_float.hpp>
#ifdef RASTRAY_HAVE_GMP
#include <boost/multiprecision/gmp.hpp>
#else
#include <boost/multiprecision/cpp_int.hpp>
#endif
#include <glm/glm.hpp>

namespace rastray::geometry::test {

#ifdef RASTRAY_HAVE_GMP
using Q = boost::multiprecision::mpq_rational;  // exact: every double converts exactly
inline constexpr const char* kExactName = "GMP mpq";
#else
using Q = boost::multiprecision::cpp_rational;
inline constexpr const char* kExactName = "Boost cpp_rational";
#endif
// 50 decimal digits (~166 bits): far below one double ulp for everything the tests compute with it.
using HP = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>, boost::multiprecision::et_off>;

// RASTRAY_LONG=1 selects the long runs (e.g. 10 million watertight rays) instead of the quick default.
inline bool long_run() {
  const char* v = std::getenv("RASTRAY_LONG");
  return v && std::strcmp(v, "0") != 0 && *v != 0;
}

// Seeded generator: every run sees the same inputs.
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(uint64_t seed) : gen(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
  glm::dvec2 vec2(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi)}; }
  glm::dvec3 vec3(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  glm::dvec3 grid3(int n) { return {double(integer(0, n)), double(integer(0, n)), double(integer(0, n))}; }
  glm::dvec2 grid2(int n) { return {double(integer(0, n)), double(integer(0, n))}; }
  glm::dvec3 unit3() {
    glm::dvec3 v;
    do v = vec3(-1, 1);
    while (glm::dot(v, v) > 1 || glm::dot(v, v) < 1e-4);
    return glm::normalize(v);
  }
};

// Distance in units in the last place between two finite doubles of the same sign (or zero).
inline double ulps_between(double a, double b) {
  if (a == b) return 0;
  auto key = [](double x) {
    int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<int64_t>::min() - i : i;  // monotone in x
  };
  return std::abs(double(key(a)) - double(key(b)));
}
// Error of a double against a high-precision value, in ulps of the reference's magnitude.
inline double ulps_error(double computed, const HP& exact) {
  double e = static_cast<double>(exact);
  double ulp = std::nextafter(std::abs(e), std::numeric_limits<double>::infinity()) - std::abs(e);
  HP diff = abs(HP(computed) - exact);
  return static_cast<double>(diff / HP(ulp));
}

inline int sign_of(const Q& q) { return q.sign(); }

// Exact orientation determinants in rationals, straight from the definitions.
inline Q orient2d_q(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  Q acx = Q(a.x) - Q(c.x), acy = Q(a.y) - Q(c.y), bcx = Q(b.x) - Q(c.x), bcy = Q(b.y) - Q(c.y);
  return acx * bcy - acy * bcx;
}
inline Q orient3d_q(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  Q adx = Q(a.x) - Q(d.x), ady = Q(a.y) - Q(d.y), adz = Q(a.z) - Q(d.z);
  Q bdx = Q(b.x) - Q(d.x), bdy = Q(b.y) - Q(d.y), bdz = Q(b.z) - Q(d.z);
  Q cdx = Q(c.x) - Q(d.x), cdy = Q(c.y) - Q(d.y), cdz = Q(c.z) - Q(d.z);
  return adx * (bdy * cdz - bdz * cdy) - ady * (bdx * cdz - bdz * cdx) + adz * (bdx * cdy - bdy * cdx);
}

}  // namespace rastray::geometry::test
