#include "common/scene/analytic_meshes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/geometry/axis_frame.h"

namespace rastray::shapes {

namespace {
constexpr double kPi = std::numbers::pi;

// A point of a profile curve in the (distance from the axis, height along it) plane, with its unit normal.
struct ProfilePoint {
  double rho, z;
  double n_rho, n_z;
};

// The surface of revolution of `profile` about the axis through `origin`: `segments` steps around, the
// seam's vertices doubled so uv runs 0..1. Triangles that a zero radius collapses (the poles) are left out.
void revolve(const glm::dvec3& origin, const glm::dvec3& axis, const std::vector<ProfilePoint>& profile,
             int segments, MeshData& m) {
  const auto [e1, e2] = geometry::axis_frame(axis);
  const uint32_t base = uint32_t(m.positions.size()), rows = uint32_t(profile.size());
  for (int i = 0; i <= segments; ++i) {
    double u = 2 * kPi * (i % segments) / segments;
    glm::dvec3 out = std::cos(u) * e1 + std::sin(u) * e2;  // away from the axis at this angle
    for (uint32_t j = 0; j < rows; ++j) {
      const ProfilePoint& p = profile[j];
      m.positions.push_back(origin + p.rho * out + p.z * axis);
      m.normals.push_back(glm::vec3(p.n_rho * out + p.n_z * axis));
      m.uvs.push_back(glm::vec2(float(i) / float(segments), rows > 1 ? float(j) / float(rows - 1) : 0.0f));
    }
  }
  for (int i = 0; i < segments; ++i) {
    for (uint32_t j = 0; j + 1 < rows; ++j) {
      uint32_t a = base + i * rows + j, b = a + rows;  // (i, j) and (i + 1, j)
      if (profile[j].rho != 0) m.triangles.push_back({a, b, a + 1});
      if (profile[j + 1].rho != 0) m.triangles.push_back({b, b + 1, a + 1});
    }
  }
}

// A circular arc of the profile: centre (rho, z), radius r, angles a0..a1, `steps` chords.
void arc(std::vector<ProfilePoint>& out, const glm::dvec2& centre, double r, double a0, double a1, int steps) {
  for (int k = 0; k <= steps; ++k) {
    double a = a0 + (a1 - a0) * k / steps;
    double c = std::cos(a), s = std::sin(a);
    out.push_back({std::max(0.0, centre.x + r * c), centre.y + r * s, c, s});
  }
}

// Segments around the torus's tube. Equal sagittas: (R + r) / n^2 = r / m^2 around the big circle and the tube.
int tube_segments(const geometry::Torus& t, int segments) {
  return std::max(8, int(std::ceil(segments * std::sqrt(t.minor / (t.major + t.minor)))));
}
// A capsule's rings in each end's quarter circle.
int capsule_rings(int segments) { return std::max(2, segments / 4); }
}  // namespace

MeshData torus_mesh(const geometry::Torus& t, int segments) {
  const int tube = tube_segments(t, segments);
  std::vector<ProfilePoint> profile;
  arc(profile, {t.major, 0}, t.minor, -kPi, kPi, tube);
  MeshData m;
  revolve(t.center, glm::normalize(t.axis), profile, segments, m);
  return m;
}

MeshData cylinder_mesh(const geometry::Cylinder& c, int segments) {
  glm::dvec3 axis = c.p1 - c.p0;
  double h = glm::length(axis);
  MeshData m;
  revolve(c.p0, axis / h, {{c.radius, 0, 1, 0}, {c.radius, h, 1, 0}}, segments, m);
  if (c.caps) {  // each disc its own vertices, so its normal is the axis' (no rounding of the edge)
    revolve(c.p0, axis / h, {{0, 0, 0, -1}, {c.radius, 0, 0, -1}}, segments, m);
    revolve(c.p0, axis / h, {{c.radius, h, 0, 1}, {0, h, 0, 1}}, segments, m);
  }
  return m;
}

MeshData capsule_mesh(const geometry::Capsule& c, int segments) {
  glm::dvec3 axis = c.p1 - c.p0;
  double h = glm::length(axis);
  glm::dvec3 a = h > 0 ? axis / h : glm::dvec3(0, 0, 1);
  const int rings = capsule_rings(segments);
  std::vector<ProfilePoint> profile;
  arc(profile, {0, 0}, c.radius, -kPi / 2, 0, rings);  // the end sphere at p0, from its pole to the tube
  arc(profile, {0, h}, c.radius, 0, kPi / 2, rings);  // then the one at p1, up to its pole
  MeshData m;
  revolve(c.p0, a, profile, segments, m);
  return m;
}

size_t analytic_mesh_triangles(const AnalyticShape& shape, int segments) {
  // revolve() makes at most two triangles per segment and pair of profile points.
  const size_t n = size_t(segments);
  if (auto* t = std::get_if<geometry::Torus>(&shape.shape)) return 2 * n * size_t(tube_segments(*t, segments));
  if (auto* c = std::get_if<geometry::Cylinder>(&shape.shape)) return (c->caps ? 6 : 2) * n;
  return 2 * n * (2 * size_t(capsule_rings(segments)) + 1);
}

MeshData analytic_mesh(const AnalyticShape& shape, int segments) {
  if (auto* t = std::get_if<geometry::Torus>(&shape.shape)) return torus_mesh(*t, segments);
  if (auto* c = std::get_if<geometry::Cylinder>(&shape.shape)) return cylinder_mesh(*c, segments);
  return capsule_mesh(std::get<geometry::Capsule>(shape.shape), segments);
}

}  // namespace rastray::shapes
