#include "common/geometry/cylinder_capsule.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/axis_frame.h"
#include "common/geometry/double_double.h"
#include "common/geometry/ray_sphere.h"
#include "common/geometry/unit_scale.h"

namespace rastray::geometry {

namespace {
// A tube's frame scaled to unit size: lengths times 2^ek, the power of two nearest 1 / radius, and the ray's
// direction times 2^ed, nearest 1 / |d|. The radius sets the size because the side's equation compares the
// ray's squared distance from the axis with r^2: with r ~ 1 neither square under- or overflows whatever the
// scene's unit (the segment's length enters only linearly, as the caps' heights). Both scalings are exact, so
// the scaled ray's parameter is s = t 2^(ek - ed) and t comes back exactly.
struct TubeFrame {
  int ek, ed;
  TubeFrame(double radius, const glm::dvec3& dir)
      : ek(unit_exponent(radius)), ed(unit_exponent(std::max({std::abs(dir.x), std::abs(dir.y), std::abs(dir.z)}))) {}
  glm::dvec3 length(const glm::dvec3& p) const {
    return {std::ldexp(p.x, ek), std::ldexp(p.y, ek), std::ldexp(p.z, ek)};
  }
  double length(double x) const { return std::ldexp(x, ek); }
  Ray ray(const Ray& r) const {
    return {length(r.origin), {std::ldexp(r.dir.x, ed), std::ldexp(r.dir.y, ed), std::ldexp(r.dir.z, ed)}};
  }
  double to_s(double t) const { return std::ldexp(t, ek - ed); }
  double to_t(double s) const { return std::ldexp(s, ed - ek); }
};
}  // namespace

std::optional<CylinderHit> ray_cylinder(const Ray& world_ray, const Cylinder& cyl, double t_min, double t_max) {
  const TubeFrame f(cyl.radius, world_ray.dir);
  const Ray ray = f.ray(world_ray);
  glm::dvec3 axis = f.length(cyl.p1) - f.length(cyl.p0);
  double h = glm::length(axis);
  if (!(h > 0) || !(cyl.radius > 0)) return std::nullopt;
  glm::dvec3 a = axis / h;  // unit axis; height coordinate s runs 0..h
  glm::dvec3 oc = ray.origin - f.length(cyl.p0);
  double os = glm::dot(oc, a), ds = glm::dot(ray.dir, a);
  glm::dvec3 op = oc - os * a, dp = ray.dir - ds * a;  // components perpendicular to the axis
  double r = f.length(cyl.radius), rr = r * r;
  std::optional<CylinderHit> best;
  double t_best = f.to_s(t_max);
  t_min = f.to_s(t_min);
  auto consider = [&](double t, CylinderPart part) {
    if (t > t_min && t < t_best) t_best = t, best = CylinderHit{t, part};
  };
  double A = glm::dot(dp, dp);
  if (A > 0) {  // not parallel to the axis: the side
    double B = glm::dot(op, dp), C = glm::dot(op, op) - rr;
    double l = glm::length(op - (B / A) * dp);  // distance of the (projected) line from the axis
    double disc = (r - l) * (r + l);  // r^2 - l^2 = (B^2 - A C) / A, without cancellation
    if (disc >= 0) {
      double q = -(B + std::copysign(std::sqrt(A * disc), B));  // B and the root add, never cancel
      double roots[2] = {q != 0 ? C / q : 0.0, q / A};
      for (double t : roots) {
        double s = os + t * ds;
        if (s >= 0 && s <= h) consider(t, CylinderPart::Side);
      }
    }
  }
  if (cyl.caps && ds != 0) {  // the two cap discs, planes s = 0 and s = h
    for (int cap = 0; cap < 2; ++cap) {
      double t = ((cap ? h : 0.0) - os) / ds;
      glm::dvec3 w = op + t * dp;
      if (glm::dot(w, w) <= rr) consider(t, cap ? CylinderPart::Cap1 : CylinderPart::Cap0);
    }
  }
  if (best) best->t = f.to_t(best->t);
  return best;
}

namespace {
// Where p lies against the axis: its height s along the unit axis a from p0, and its offset from the axis.
struct AxisCoordinates {
  glm::dvec3 a, radial;
  double s = 0, h = 0;
};
AxisCoordinates axis_coordinates(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p) {
  AxisCoordinates c;
  glm::dvec3 axis = p1 - p0;
  c.h = glm::length(axis);
  c.a = c.h > 0 ? axis / c.h : glm::dvec3(0, 0, 1);
  c.s = glm::dot(p - p0, c.a);
  c.radial = (p - p0) - c.s * c.a;
  return c;
}
glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  double l = glm::length(v);
  return l > 0 ? v / l : fallback;
}
// Any unit vector perpendicular to a.
glm::dvec3 perpendicular(const glm::dvec3& a) { return axis_frame(a).e1; }
// The cylinder part nearest p: the side, or (with caps) the disc at s = 0 or s = h.
CylinderPart nearest_part(const Cylinder& cyl, const AxisCoordinates& c) {
  double side = std::abs(glm::length(c.radial) - cyl.radius);
  if (!cyl.caps) return CylinderPart::Side;
  double cap0 = std::abs(c.s), cap1 = std::abs(c.s - c.h);
  if (side <= cap0 && side <= cap1) return CylinderPart::Side;
  return cap0 <= cap1 ? CylinderPart::Cap0 : CylinderPart::Cap1;
}
}  // namespace

glm::dvec3 cylinder_normal(const Cylinder& cyl, const glm::dvec3& p) {
  AxisCoordinates c = axis_coordinates(cyl.p0, cyl.p1, p);
  switch (nearest_part(cyl, c)) {
    case CylinderPart::Cap0:
      return -c.a;
    case CylinderPart::Cap1:
      return c.a;
    default:
      return unit_or(c.radial, perpendicular(c.a));
  }
}

glm::dvec3 cylinder_project(const Cylinder& cyl, const glm::dvec3& p) {
  AxisCoordinates c = axis_coordinates(cyl.p0, cyl.p1, p);
  double s = std::clamp(c.s, 0.0, c.h);
  glm::dvec3 radial = c.radial;
  switch (nearest_part(cyl, c)) {
    case CylinderPart::Cap0:
      s = 0;
      break;
    case CylinderPart::Cap1:
      s = c.h;
      break;
    default:
      radial = cyl.radius * unit_or(c.radial, perpendicular(c.a));
  }
  if (glm::length(radial) > cyl.radius) radial = cyl.radius * glm::normalize(radial);
  return cyl.p0 + s * c.a + radial;
}

namespace {
// The capsule's first hit and the part it is on: the tube (Side), or the sphere at p0 (Cap0) or p1 (Cap1).
// In the tube's frame scaled to unit size (TubeFrame), as the cylinder.
std::optional<CylinderHit> capsule_hit(const Ray& world_ray, const Capsule& world_cap, double t_min, double t_max) {
  const TubeFrame f(world_cap.radius, world_ray.dir);
  const Ray ray = f.ray(world_ray);
  const Capsule cap{f.length(world_cap.p0), f.length(world_cap.p1), f.length(world_cap.radius)};
  t_min = f.to_s(t_min);
  t_max = f.to_s(t_max);
  std::optional<CylinderHit> best;
  auto consider = [&](double t, CylinderPart part) {
    if (!best || t < best->t) best = CylinderHit{t, part};
  };
  if (auto side = ray_cylinder(ray, Cylinder{cap.p0, cap.p1, cap.radius, false}, t_min, t_max))
    consider(side->t, CylinderPart::Side);
  glm::dvec3 axis = cap.p1 - cap.p0;
  for (int end = 0; end < 2; ++end) {
    const glm::dvec3& c = end ? cap.p1 : cap.p0;
    auto roots = ray_sphere_roots(ray, c, cap.radius);
    if (!roots) continue;
    for (double t : {roots->x, roots->y}) {
      if (!(t > t_min && t < t_max)) continue;
      // Only the half-sphere beyond its end of the segment (the other half lies inside the tube).
      double s = glm::dot(ray.origin + t * ray.dir - c, axis);
      if (end ? s >= 0 : s <= 0) consider(t, end ? CylinderPart::Cap1 : CylinderPart::Cap0);
    }
  }
  if (best) best->t = f.to_t(best->t);
  return best;
}

// A root of part `part` of the tube of radius r round p0 p1 (its side, the disc at p0 or p1 with `discs`, else
// the sphere there) polished in double-double. Scaled by the power of two nearest 1 / r (exact; t unchanged):
// the side's equation compares the squared distance from the axis with r^2, so r sets its size.
double polish_tube_root(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1, double r, CylinderPart part,
                        bool discs, double t, double t_min, double t_max) {
  const double k = unit_scale(r);
  const glm::dvec3 o = k * ray.origin, d = k * ray.dir;
  DD a[3];
  for (int i = 0; i < 3; ++i) a[i] = exact_difference(k * p1[i], k * p0[i]);
  const DD aa = dot(a, a), r2 = DD(k * r) * (k * r);
  const glm::dvec3 ah(a[0].hi, a[1].hi, a[2].hi);
  const double ad = glm::dot(ah, d);
  return newton_polish(t, t_min, t_max, [&](const DD& x) {
    DD q[3];
    const glm::dvec3& from = part == CylinderPart::Cap1 && !discs ? p1 : p0;
    ray_point(o, k * from, x, d, q);
    const glm::dvec3 qh(q[0].hi, q[1].hi, q[2].hi);
    const DD qa = dot(q, a);
    if (part == CylinderPart::Side)  // (a.a) |q|^2 - (q.a)^2 - r^2 (a.a): (a.a) times (distance from the axis^2 - r^2)
      return std::pair<DD, double>{aa * dot(q, q) - qa * qa - r2 * aa, 2 * aa.hi * glm::dot(qh, d) - 2 * qa.hi * ad};
    if (discs)  // the plane q.a = 0 or q.a = a.a
      return std::pair<DD, double>{part == CylinderPart::Cap1 ? qa - aa : qa, ad};
    return std::pair<DD, double>{dot(q, q) - r2, 2 * glm::dot(qh, d)};  // the end sphere |q|^2 = r^2
  });
}
}  // namespace

std::optional<double> ray_capsule(const Ray& ray, const Capsule& cap, double t_min, double t_max) {
  auto hit = capsule_hit(ray, cap, t_min, t_max);
  return hit ? std::optional<double>(hit->t) : std::nullopt;
}

std::optional<CylinderHit> ray_cylinder_reference(const Ray& ray, const Cylinder& cyl, double t_min, double t_max) {
  auto hit = ray_cylinder(ray, cyl, t_min, t_max);
  if (hit) hit->t = polish_tube_root(ray, cyl.p0, cyl.p1, cyl.radius, hit->part, true, hit->t, t_min, t_max);
  return hit;
}

std::optional<double> ray_capsule_reference(const Ray& ray, const Capsule& cap, double t_min, double t_max) {
  auto hit = capsule_hit(ray, cap, t_min, t_max);
  if (!hit) return std::nullopt;
  return polish_tube_root(ray, cap.p0, cap.p1, cap.radius, hit->part, false, hit->t, t_min, t_max);
}

glm::dvec3 capsule_normal(const Capsule& cap, const glm::dvec3& p) {
  SegmentClosest c = closest_points_segments(cap.p0, cap.p1, p, p);
  return unit_or(p - c.c0, perpendicular(unit_or(cap.p1 - cap.p0, glm::dvec3(0, 0, 1))));
}

glm::dvec3 capsule_project(const Capsule& cap, const glm::dvec3& p) {
  SegmentClosest c = closest_points_segments(cap.p0, cap.p1, p, p);
  return c.c0 + cap.radius * capsule_normal(cap, p);
}

SegmentClosest closest_points_segments(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                                       const glm::dvec3& q1) {
  glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0, t = 0;
  if (a == 0 && e == 0) {
    // two points
  } else if (a == 0) {
    t = std::clamp(f / e, 0.0, 1.0);  // point p0 against segment q
  } else {
    double c = glm::dot(d1, r);
    if (e == 0) {
      s = std::clamp(-c / a, 0.0, 1.0);  // segment p against point q0
    } else {
      double b = glm::dot(d1, d2), denom = a * e - b * b;  // >= 0; 0 when parallel
      // Closest point of the infinite lines, s clamped; any s will do for parallel lines.
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;  // the point of line q closest to p(s)
      // Outside q's segment: clamp t and recompute s for the clamped end.
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  SegmentClosest out;
  out.s = s;
  out.t = t;
  out.c0 = p0 + s * d1;
  out.c1 = q0 + t * d2;
  glm::dvec3 d = out.c0 - out.c1;
  out.dist2 = glm::dot(d, d);
  return out;
}

bool capsules_intersect(const Capsule& a, const Capsule& b) {
  SegmentClosest c = closest_points_segments(a.p0, a.p1, b.p0, b.p1);
  double r = a.radius + b.radius;
  return c.dist2 <= r * r;
}

}  // namespace rastray::geometry
