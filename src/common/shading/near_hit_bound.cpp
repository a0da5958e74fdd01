#include "common/shading/near_hit_bound.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "common/shading/rounding_bound.h"

namespace rastray {

namespace {
double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
}  // namespace

double triangle_near_bound(const geometry::Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                           Precision precision) {
  const double u = precision == Precision::Float ? kFloatRoundoff : kDoubleRoundoff;
  const glm::dvec3& d = ray.dir;
  // The test's frame (ray_triangle_watertight): z along the direction's largest axis, then sheared so the ray
  // is the z axis; the winding swap does not change a magnitude.
  const glm::dvec3 ad = glm::abs(d);
  const int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2), kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  const double sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0 / d[kz];
  const glm::dvec3 p[3] = {p0, p1, p2};
  double x[3], y[3], mx = 0, my = 0, mz = 0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 a = p[k] - ray.origin;
    x[k] = a[kx] - sx * a[kz];
    y[k] = a[ky] - sy * a[kz];
    // Magnitudes before cancellation: the vertex's own coordinate and its shear add up.
    mx = std::max(mx, std::abs(a[kx]) + std::abs(sx * a[kz]));
    my = std::max(my, std::abs(a[ky]) + std::abs(sy * a[kz]));
    mz = std::max(mz, std::abs(sz * a[kz]));
  }
  const double e[3] = {x[2] * y[1] - y[2] * x[1], x[0] * y[2] - y[0] * x[2], x[1] * y[0] - y[1] * x[0]};
  const double det = std::abs(e[0] + e[1] + e[2]), me = std::max({std::abs(e[0]), std::abs(e[1]), std::abs(e[2])});
  if (!(det > 0)) return INFINITY;  // the ray in the triangle's plane: the test has no t to trust
  // A sheared x or y: the vertex minus the origin, the shear's quotient, its product, the difference (five
  // roundings, one more for float's conversion of the direction); z: the quotient 1/d_z, the difference, the
  // product (three, plus one).
  const double ex = gamma(5, u) * mx, ey = gamma(5, u) * my, ez = gamma(4, u) * mz;
  // An edge value x_q y_r - y_q x_r: two products and a difference of the rounded coordinates.
  const double ee = 2 * (gamma(2, u) * mx * my + ey * mx + ex * my);
  // The scaled distance e0 z0 + e1 z1 + e2 z2: three products, two sums of rounded factors; t = that / det.
  const double test = 3 * (gamma(3, u) * me * mz + ee * mz + ez * me) / det;
  // The origin's own error (its point's rounding), seen along the triangle's normal: a plane through the point
  // (the wall at a floor point on its foot) is crossed within that of the origin, the ray's way across it.
  const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
  const double origin = glm::dot(glm::abs(n), ray.origin_error) / std::abs(glm::dot(n, d));
  return test + origin;
}

namespace {
// |centre| + size: the scale of the roundings in the shape's projection (surface.cpp) and its root.
double shape_magnitude(const geometry::Torus& t) { return glm::length(t.center) + t.major + t.minor; }
double shape_magnitude(const geometry::Cylinder& c) {
  return std::max(glm::length(c.p0), glm::length(c.p1)) + c.radius;
}
double shape_magnitude(const geometry::Capsule& c) { return std::max(glm::length(c.p0), glm::length(c.p1)) + c.radius; }
}  // namespace

double curved_near_bound(const Scene& scene, uint32_t prim, const geometry::Ray& ray,
                         const geometry::RootFinding& finding) {
  const double length = glm::length(ray.dir);
  // The origin's own error, once across (a curved surface's angle to the ray is not known before its root).
  double world = glm::length(ray.origin_error);
  if (const Sphere* s = scene.sphere_of(prim)) {
    // The compensated roots are a few ulps off; the point's projection onto the sphere is bounded the same.
    world += gamma(8) * (max_abs(glm::dvec3(s->center)) + std::abs(double(s->radius)));
  } else if (const AnalyticShape* a = scene.analytic_of(prim)) {
    world += gamma(64) * std::visit([](const auto& shape) { return shape_magnitude(shape); }, a->shape);
    // A torus root is refined only to `tolerance` of the chord it is solved on: at most the origin's distance
    // from the centre plus the bounding box's diagonal, 2 sqrt(3) (R + r).
    if (const auto* t = std::get_if<geometry::Torus>(&a->shape))
      world += finding.tolerance * (glm::length(ray.origin - t->center) + 4 * (t->major + t->minor));
  }
  return length > 0 ? world / length : INFINITY;
}

}  // namespace rastray
