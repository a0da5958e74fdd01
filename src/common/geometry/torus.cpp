#include "common/geometry/torus.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/axis_frame.h"
#include "common/geometry/double_double.h"
#include "common/geometry/polynomial.h"
#include "common/geometry/quartic.h"
#include "common/geometry/ray_sphere.h"
#include "common/geometry/sturm.h"
#include "common/geometry/torus_quartic.h"
#include "common/geometry/unit_scale.h"

namespace rastray::geometry {

namespace {
// The torus's frame (e1, e2, axis) (axis_frame.h).
template <class V>
void frame(const V& axis, V& e1, V& e2) {
  AxisFrame<V> f = axis_frame(axis);
  e1 = f.e1;
  e2 = f.e2;
}

template <class V>
V to_local(const V& v, const V& e1, const V& e2, const V& axis) {
  return {glm::dot(v, e1), glm::dot(v, e2), glm::dot(v, axis)};
}

// The ray in the torus's own frame (centre at 0, axis +z) scaled to unit size: lengths times k, the power of
// two nearest 1 / (R + r), with a unit direction. The point at u is o + u d, u = t * len, len = k |dir|: the
// scaling is exact, so a torus and ray scaled by a power of two give the finders the very same numbers, and
// t comes back as u / len with no rounding but the division's.
struct LocalRay {
  glm::dvec3 o, d;
  double len = 0;
  double k = 1;  // the scale: R k and r k are the radii the finders see
};

LocalRay local_ray(const Ray& ray, const Torus& torus) {
  LocalRay l;
  l.k = unit_scale(torus.major + torus.minor);
  const double len = unit_safe_length(ray.dir);
  glm::dvec3 e1, e2;
  frame(torus.axis, e1, e2);
  l.o = l.k * to_local(ray.origin - torus.center, e1, e2, torus.axis);  // the centre subtracted in double first
  l.d = to_local(ray.dir / len, e1, e2, torus.axis);
  l.len = l.k * len;
  return l;
}

double local_distance(const glm::dvec3& q, double R, double r) { return std::hypot(std::hypot(q.x, q.y) - R, q.z) - r; }

// The part [u_lo, u_hi] of the ray's range [u_min, u_max] inside the bounding volume; nothing when it misses.
std::optional<glm::dvec2> bounded_chord(const LocalRay& l, double R, double r, RootBound bound, double u_min,
                                        double u_max) {
  glm::dvec2 chord;
  // Both volumes' chords are widened by their rounding, so a root on the volume's surface is kept.
  const double pad = 1e-12 * (glm::length(l.o) + R + r);
  if (bound == RootBound::Sphere) {
    // Plain Hearn-Baker: a few ulps off (ray_sphere.h), far inside the pad, and ~15x cheaper than the
    // compensated roots, which a bound does not need.
    auto c = ray_sphere_roots_fast(Ray{l.o, l.d}, glm::dvec3(0), (R + r) * (1 + 1e-12));
    if (!c) return std::nullopt;
    chord = *c + glm::dvec2(-pad, pad);
  } else if (bound == RootBound::Box) {  // slabs of the box |x|, |y| <= R + r, |z| <= r
    chord = {-INFINITY, INFINITY};
    const double half[3] = {R + r, R + r, r};
    for (int a = 0; a < 3; ++a) {
      if (l.d[a] == 0) {
        if (std::abs(l.o[a]) > half[a]) return std::nullopt;
        continue;
      }
      double t0 = (-half[a] - l.o[a]) / l.d[a], t1 = (half[a] - l.o[a]) / l.d[a];
      chord.x = std::max(chord.x, std::min(t0, t1));
      chord.y = std::min(chord.y, std::max(t0, t1));
    }
    chord += glm::dvec2(-pad, pad);
  } else {  // no bound: the whole range, up to where the ray is past every point of the torus
    chord = {u_min, glm::length(l.o) + R + r};
  }
  double lo = std::max(chord.x, u_min), hi = std::min(chord.y, u_max);
  if (!(lo <= hi)) return std::nullopt;
  return glm::dvec2(lo, hi);
}

// The first root in [0, span] of the quartic c, by a method that works on the polynomial.
std::optional<double> first_polynomial_root(const double* c, double span, const RootFinding& f, RootStats& stats) {
  double roots[4];
  int n = 0;
  switch (f.method) {
    case RootFinder::Isolate:
      n = polynomial_roots(c, 4, 0.0, span, roots);
      break;
    case RootFinder::Sturm:
      n = sturm_roots(c, 4, 0.0, span, f.tolerance * span, roots, &stats.steps);
      break;
    case RootFinder::ClosedForm:
      n = quartic_roots_closed_form(c, roots);
      break;
    case RootFinder::Newton: {
      // From the volume's entry, no bracket: it converges to whichever root its path leads to, or to none.
      double s = 0, dc[4] = {c[1], 2 * c[2], 3 * c[3], 4 * c[4]};
      for (int i = 0; i < f.max_steps; ++i) {
        ++stats.steps;
        double slope = poly_eval(dc, 3, s);
        if (slope == 0) return std::nullopt;
        double step = poly_eval(c, 4, s) / slope;
        s -= step;
        if (std::abs(step) <= f.tolerance * span) {
          roots[n++] = s;
          break;
        }
      }
      break;
    }
    case RootFinder::March:
      break;  // not on the polynomial (march_torus)
  }
  for (int i = 0; i < n; ++i)
    if (roots[i] >= 0 && roots[i] <= span) return roots[i];
  return std::nullopt;
}

// Sphere tracing from e along d: step by the distance to the surface until within the tolerance of it.
std::optional<double> march_torus(const glm::dvec3& e, const glm::dvec3& d, const glm::dvec2& radii, double span,
                                  const RootFinding& f, RootStats& stats) {
  const double R = radii.x, r = radii.y;
  double s = 0, eps = f.tolerance * span;
  for (int i = 0; i < f.max_steps && s <= span; ++i) {
    ++stats.steps;
    double dist = local_distance(e + s * d, R, r);
    if (std::abs(dist) <= eps) return s;
    s += std::abs(dist);
  }
  return std::nullopt;
}
}  // namespace

double torus_implicit(const Torus& torus, const glm::dvec3& p) {
  glm::dvec3 e1, e2;
  frame(torus.axis, e1, e2);
  glm::dvec3 q = to_local(p - torus.center, e1, e2, torus.axis);
  double R = torus.major, r = torus.minor;
  double g = glm::dot(q, q) + R * R - r * r;
  return g * g - 4 * R * R * (q.x * q.x + q.y * q.y);
}

double torus_distance(const Torus& torus, const glm::dvec3& p) {
  glm::dvec3 e1, e2;
  frame(torus.axis, e1, e2);
  return local_distance(to_local(p - torus.center, e1, e2, torus.axis), torus.major, torus.minor);
}

namespace {
// The point of the tube's centre circle nearest p: C + R (p - C)_perp / |(p - C)_perp| (C itself on the axis).
glm::dvec3 nearest_ring_point(const Torus& torus, const glm::dvec3& p) {
  glm::dvec3 v = p - torus.center;
  glm::dvec3 radial = v - glm::dot(v, torus.axis) * torus.axis;
  double len = glm::length(radial);
  return len > 0 ? torus.center + torus.major * (radial / len) : torus.center;
}
}  // namespace

glm::dvec3 torus_normal(const Torus& torus, const glm::dvec3& p) {
  glm::dvec3 n = p - nearest_ring_point(torus, p);  // out from the ring to p
  double nl = glm::length(n);
  return nl > 0 ? n / nl : torus.axis;
}

glm::dvec3 torus_project(const Torus& torus, const glm::dvec3& p) {
  return nearest_ring_point(torus, p) + torus.minor * torus_normal(torus, p);
}

std::optional<double> ray_torus(const Ray& ray, const Torus& torus, double t_min, double t_max,
                                const RootFinding& finding, RootStats* stats) {
  RootStats local;
  RootStats& st = stats ? *stats : local;
  LocalRay l = local_ray(ray, torus);
  if (!(l.len > 0)) return std::nullopt;
  const double R = l.k * torus.major, r = l.k * torus.minor;
  auto chord = bounded_chord(l, R, r, finding.bound, t_min * l.len, t_max * l.len);
  if (!chord) {
    st.bound_rejected = true;
    return std::nullopt;
  }
  // Restart at the chord's start: p(s) = e + s d with |e| about R + r ~ 1 keeps the coefficients O(1).
  double u0 = chord->x, span = chord->y - chord->x;
  glm::dvec3 e = l.o + u0 * l.d;
  std::optional<double> s;
  if (finding.method == RootFinder::March) {
    s = march_torus(e, l.d, {R, r}, span, finding, st);
  } else {
    double c[5];  // the quartic along e + s d in the torus's own frame (torus_quartic.h)
    torus_quartic(Ray{e, l.d}, Torus{glm::dvec3(0), glm::dvec3(0, 0, 1), R, r}, c);
    s = first_polynomial_root(c, span, finding, st);
  }
  if (!s) return std::nullopt;
  double t = (u0 + *s) / l.len;
  if (t > t_min && t < t_max) return t;
  return std::nullopt;
}

std::optional<double> ray_torus_reference(const Ray& ray, const Torus& torus, double t_min, double t_max) {
  auto t = ray_torus(ray, torus, t_min, t_max);
  if (!t) return std::nullopt;
  // Everything scaled by the power of two nearest 1 / (R + r) (exact: t is unchanged), so the quartic's terms
  // are O(1) whatever the scene's scale; the axis is used as given, its length divided out of the equation.
  const double k = unit_scale(torus.major + torus.minor);
  const glm::dvec3 a = torus.axis, d = k * ray.dir;
  const DD aa = DD(a.x) * a.x + DD(a.y) * a.y + DD(a.z) * a.z;
  const double ad = glm::dot(a, d);
  const DD R2 = DD(k * torus.major) * (k * torus.major), r2 = DD(k * torus.minor) * (k * torus.minor);
  // (a.a) G^2 + 4 R^2 ((q.a)^2 - r^2 (a.a)), G = |q|^2 - R^2 - r^2: the quartic times a.a, in the form whose
  // terms do not cancel near a thin tube (the plain (|q|^2 + R^2 - r^2)^2 - 4 R^2 rho^2 loses (R / r)^2 there).
  return newton_polish(*t, t_min, t_max, [&](const DD& x) {
    DD q[3];
    ray_point(k * ray.origin, k * torus.center, x, d, q);
    const DD G = dot(q, q) - (R2 + r2), qa = q[0] * a.x + q[1] * a.y + q[2] * a.z;
    const DD value = aa * G * G + DD(4) * R2 * (qa * qa - r2 * aa);
    const double qd = q[0].hi * d.x + q[1].hi * d.y + q[2].hi * d.z;
    const double slope = aa.hi * 2 * G.hi * 2 * qd + 4 * R2.hi * 2 * qa.hi * ad;
    return std::pair<DD, double>{value, slope};
  });
}

}  // namespace rastray::geometry
