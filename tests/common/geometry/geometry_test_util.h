// Shared by the geometry tests: seeded random inputs, ulp distances, the RASTRAY_LONG switch, and the
// references: exact rationals (GMP's mpq through Boost.Multiprecision when GMP is there, else
// Boost's own cpp_rational) and a 50-digit binary float (header-only, fixed size: no allocation).
#pragma once
#include <algorithm>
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

// Exact reference: solve a0 + t (a1 - a0) = b0 + s (b1 - b0) in rationals; for parallel segments,
// collinearity and 1D overlap of the projections on the longer axis.
inline bool segments_intersect_q(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0,
                                 const glm::dvec2& b1) {
  Q ux = Q(a1.x) - Q(a0.x), uy = Q(a1.y) - Q(a0.y), wx = Q(b1.x) - Q(b0.x), wy = Q(b1.y) - Q(b0.y);
  Q px = Q(b0.x) - Q(a0.x), py = Q(b0.y) - Q(a0.y);
  Q den = ux * wy - uy * wx;
  if (den != 0) {
    Q t = (px * wy - py * wx) / den, s = (px * uy - py * ux) / den;
    return t >= 0 && t <= 1 && s >= 0 && s <= 1;
  }
  // Parallel (or a zero-length segment): every point of one on the other's line?
  auto on_line = [](const Q& ox, const Q& oy, const Q& dx, const Q& dy, const glm::dvec2& p) {
    return dx * (Q(p.y) - oy) - dy * (Q(p.x) - ox) == 0;
  };
  bool a_point = ux == 0 && uy == 0, b_point = wx == 0 && wy == 0;
  if (a_point && b_point) return a0 == b0;
  if (!a_point && !on_line(Q(a0.x), Q(a0.y), ux, uy, b0)) return false;
  if (a_point && !on_line(Q(b0.x), Q(b0.y), wx, wy, a0)) return false;
  if (!a_point && !b_point && !on_line(Q(a0.x), Q(a0.y), ux, uy, b1)) return false;
  auto overlap = [](double p0, double p1, double q0, double q1) {
    return std::max(std::min(p0, p1), std::min(q0, q1)) <= std::min(std::max(p0, p1), std::max(q0, q1));
  };
  return overlap(a0.x, a1.x, b0.x, b1.x) && overlap(a0.y, a1.y, b0.y, b1.y);
}

}  // namespace rastray::geometry::test

namespace rastray::geometry::test {

// Is p in the closed 2D triangle abc? Rational barycentrics; a degenerate triangle is its edges.
inline bool point_in_triangle_q(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  Q bx = Q(b.x) - Q(a.x), by = Q(b.y) - Q(a.y), cx = Q(c.x) - Q(a.x), cy = Q(c.y) - Q(a.y);
  Q px = Q(p.x) - Q(a.x), py = Q(p.y) - Q(a.y);
  Q den = bx * cy - by * cx;
  if (den == 0)
    return segments_intersect_q(p, p, a, b) || segments_intersect_q(p, p, b, c) || segments_intersect_q(p, p, c, a);
  Q beta = (px * cy - py * cx) / den, gamma = (bx * py - by * px) / den;
  return beta >= 0 && gamma >= 0 && beta + gamma <= 1;
}

// Do two closed convex 2D polygons (possibly flat, any winding) overlap? Separating axes in
// rationals: every edge normal of both, plus the x and y axes, which complete the set for flat input.
inline bool convex_overlap_q(const glm::dvec2* a, int na, const glm::dvec2* b, int nb) {
  auto separated_on = [&](const Q& nx, const Q& ny) {
    if (nx == 0 && ny == 0) return false;
    Q amin, amax, bmin, bmax;
    for (int i = 0; i < na; ++i) {
      Q v = nx * Q(a[i].x) + ny * Q(a[i].y);
      if (i == 0 || v < amin) amin = v;
      if (i == 0 || v > amax) amax = v;
    }
    for (int i = 0; i < nb; ++i) {
      Q v = nx * Q(b[i].x) + ny * Q(b[i].y);
      if (i == 0 || v < bmin) bmin = v;
      if (i == 0 || v > bmax) bmax = v;
    }
    return amax < bmin || bmax < amin;
  };
  if (separated_on(1, 0) || separated_on(0, 1)) return false;
  for (int pass = 0; pass < 2; ++pass) {
    const glm::dvec2* p = pass ? b : a;
    int n = pass ? nb : na;
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 &u = p[i], &v = p[(i + 1) % n];
      if (separated_on(Q(u.y) - Q(v.y), Q(v.x) - Q(u.x))) return false;
    }
  }
  return true;
}

}  // namespace rastray::geometry::test
