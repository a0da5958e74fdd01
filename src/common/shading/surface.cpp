#include "common/shading/surface.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/geometry/axis_frame.h"
#include "common/shading/rounding_bound.h"

namespace rastray {

namespace {
// Flip both normals toward the viewer: the scenes are not assumed consistently wound. Seen from the point in
// double (h.point must be set): the float position can be on the other side of a plane the eye grazes.
void face_viewer(SurfaceHit& h, const glm::dvec3& eye) {
  const glm::dvec3 to_eye = eye - h.point;
  if (glm::dot(glm::dvec3(h.geometric_normal), to_eye) < 0) h.geometric_normal = -h.geometric_normal;
  if (glm::dot(h.normal, h.geometric_normal) < 0) h.normal = -h.normal;
}

// Per axis, how far P = b0 P0 + b1 P1 + b2 P2 (b0 = (1 - b1) - b2, all in double) may lie from the exact
// combination of the float vertices, and the rounding of a ray test from P against this triangle.
glm::dvec3 triangle_point_error(const glm::dvec3 (&p)[3], const glm::dvec3& point, glm::dvec2 bary) {
  const double b1 = bary.x, b2 = bary.y, b0 = 1.0 - b1 - b2;
  // n = 3: per axis one product and two sums; b0's own two roundings add up to u(|1 - b1| + |b0|) times |P0|.
  glm::dvec3 err = gamma(3) * (glm::abs(b0 * p[0]) + glm::abs(b1 * p[1]) + glm::abs(b2 * p[2])) +
                   gamma(2) * (std::abs(1.0 - b1) + std::abs(b0)) * glm::abs(p[0]);
  // A shadow ray from P meets the triangle's own plane at t ~ 0, computed from the vertices relative to P:
  // n = 24 covers the deepest chain in the watertight t (shear, edge values, scaled distance, division; the
  // Moller and plane tests are shorter), relative to the largest vertex coordinate seen from P. For a well
  // shaped triangle: a sliver's edge values lose more (docs/stiff_cases.md, case 14).
  double extent = 0;
  for (const glm::dvec3& v : p) {
    glm::dvec3 d = glm::abs(v - point);
    extent = std::max({extent, d.x, d.y, d.z});
  }
  return err + glm::dvec3(gamma(24) * extent);
}
}  // namespace

SurfaceHit triangle_surface(const Scene& scene, uint32_t tri, glm::dvec2 bary, const glm::dvec3& eye) {
  const Triangle& t = scene.triangles[tri];
  SurfaceHit h;
  h.prim = tri;
  h.bary = bary;
  h.material = t.material;
  double b0 = 1.0 - bary.x - bary.y;
  glm::dvec3 p0 = scene.positions[t.v[0]], p1 = scene.positions[t.v[1]], p2 = scene.positions[t.v[2]];
  glm::dvec3 p = b0 * p0 + bary.x * p1 + bary.y * p2;  // P = b0 P0 + b1 P1 + b2 P2
  h.position = glm::vec3(p);
  h.point = p;
  h.point_error = triangle_point_error({p0, p1, p2}, p, bary);
  h.geometric_normal = glm::vec3(glm::normalize(glm::cross(p1 - p0, p2 - p0)));
  if (!scene.normals.empty()) {
    glm::vec3 n = float(b0) * scene.normals[t.v[0]] + float(bary.x) * scene.normals[t.v[1]] +
                  float(bary.y) * scene.normals[t.v[2]];
    float len = glm::length(n);
    h.normal = len > 0 ? n / len : h.geometric_normal;
  } else {
    h.normal = h.geometric_normal;
  }
  if (!scene.uvs.empty()) {
    h.uv = float(b0) * scene.uvs[t.v[0]] + float(bary.x) * scene.uvs[t.v[1]] + float(bary.y) * scene.uvs[t.v[2]];
  }
  face_viewer(h, eye);
  return h;
}

SurfaceHit sphere_surface(const Scene& scene, size_t s, const glm::dvec3& point, const glm::dvec3& eye) {
  const Sphere& sp = scene.spheres[s];
  SurfaceHit h;
  h.prim = scene.sphere_prim(s);
  h.material = sp.material;
  h.position = glm::vec3(point);
  const glm::dvec3 c(sp.center);
  glm::dvec3 n = glm::normalize(point - c);
  // Projected onto the sphere, C + r n: its error depends on the centre and radius only, not on where the
  // ray came from. n = 8: the difference, the length (dot, sqrt), the division, the product and the sum.
  h.point = c + double(sp.radius) * n;
  h.point_error = gamma(8) * (glm::abs(c) + glm::dvec3(std::abs(double(sp.radius))));
  h.normal = h.geometric_normal = glm::vec3(n);
  // u around the y axis, v from the south pole (0) to the north pole (1).
  double u = 0.5 + std::atan2(n.z, n.x) / (2 * std::numbers::pi);
  double v = 0.5 + std::asin(glm::clamp(n.y, -1.0, 1.0)) / std::numbers::pi;
  h.uv = glm::vec2(float(u), float(v));
  face_viewer(h, eye);
  return h;
}

namespace {
// The angle of p - origin around the unit axis, as u in [0, 1).
double around_axis(const glm::dvec3& p, const glm::dvec3& origin, const glm::dvec3& axis) {
  const geometry::AxisFrame<glm::dvec3> f = geometry::axis_frame(axis);
  glm::dvec3 v = p - origin;
  return 0.5 + std::atan2(glm::dot(v, f.e2), glm::dot(v, f.e1)) / (2 * std::numbers::pi);
}

struct ShapePoint {
  glm::dvec3 point, normal;
  glm::dvec2 uv;
  double magnitude;  // |centre| + size: the scale of the roundings in the projection
};

ShapePoint shape_point(const geometry::Torus& t, const glm::dvec3& p) {
  glm::dvec3 q = geometry::torus_project(t, p), n = geometry::torus_normal(t, p);
  // v once around the tube, the angle phi of n = cos(phi) out + sin(phi) axis (0 at the outer equator);
  // u round(R / r) times around the axis, so the texture's cells come out about square.
  glm::dvec3 radial = (q - t.center) - glm::dot(q - t.center, t.axis) * t.axis;
  double out_len = glm::length(radial);
  glm::dvec3 out = out_len > 0 ? radial / out_len : glm::dvec3(0);
  double v = 0.5 + std::atan2(glm::dot(n, t.axis), glm::dot(n, out)) / (2 * std::numbers::pi);
  double turns = std::max(1.0, std::round(t.major / t.minor));
  return {q, n, {turns * around_axis(q, t.center, t.axis), v}, glm::length(t.center) + t.major + t.minor};
}
ShapePoint shape_point(const geometry::Cylinder& c, const glm::dvec3& p) {
  glm::dvec3 q = geometry::cylinder_project(c, p), axis = glm::normalize(c.p1 - c.p0);
  double h = glm::length(c.p1 - c.p0);
  return {q, geometry::cylinder_normal(c, p), {around_axis(q, c.p0, axis), glm::dot(q - c.p0, axis) / h},
          std::max(glm::length(c.p0), glm::length(c.p1)) + c.radius};
}
ShapePoint shape_point(const geometry::Capsule& c, const glm::dvec3& p) {
  glm::dvec3 q = geometry::capsule_project(c, p), d = c.p1 - c.p0;
  double h2 = glm::dot(d, d);
  glm::dvec3 axis = h2 > 0 ? d / std::sqrt(h2) : glm::dvec3(0, 0, 1);
  return {q, geometry::capsule_normal(c, p),
          {around_axis(q, c.p0, axis), h2 > 0 ? glm::clamp(glm::dot(q - c.p0, d) / h2, 0.0, 1.0) : 0.5},
          std::max(glm::length(c.p0), glm::length(c.p1)) + c.radius};
}
}  // namespace

SurfaceHit analytic_surface(const Scene& scene, size_t a, const glm::dvec3& point, const glm::dvec3& eye) {
  const AnalyticShape& shape = scene.analytic[a];
  ShapePoint sp = std::visit([&](const auto& s) { return shape_point(s, point); }, shape.shape);
  SurfaceHit h;
  h.prim = scene.analytic_prim(a);
  h.material = shape.material;
  h.position = glm::vec3(sp.point);
  h.point = sp.point;
  // The projection is some 30 roundings deep (frames, lengths, divisions), each at most an ulp of the
  // magnitude; 64 leaves headroom for the root's own rounding a shadow ray meets when it leaves the surface.
  h.point_error = glm::dvec3(gamma(64) * sp.magnitude);
  h.normal = h.geometric_normal = glm::vec3(sp.normal);
  h.uv = glm::vec2(sp.uv);
  face_viewer(h, eye);
  return h;
}

}  // namespace rastray
