#include "common/step/cursor_outline.h"

#include <cmath>
#include <numbers>

#include "common/scene/analytic_shape.h"

namespace rastray {

std::optional<glm::dvec2> project_to_screen(const CameraFrame& cam, const glm::dvec3& p) {
  glm::dvec3 e = cam.to_eye(p);
  double depth = -e.z;
  if (!(depth >= cam.near_plane)) return std::nullopt;
  // Perspective divide to normalized device coordinates, then to pixels with y down.
  double ndc_x = e.x / (depth * cam.tan_half_fovy * cam.aspect), ndc_y = e.y / (depth * cam.tan_half_fovy);
  return glm::dvec2((ndc_x + 1.0) * 0.5 * cam.width, (1.0 - ndc_y) * 0.5 * cam.height);
}

void outline_polygon(const CameraFrame& cam, std::span<const glm::dvec3> points, std::vector<ScreenSegment>& out) {
  for (size_t i = 0; i < points.size(); ++i) {
    auto a = project_to_screen(cam, points[i]), b = project_to_screen(cam, points[(i + 1) % points.size()]);
    if (a && b) out.push_back({*a, *b});
  }
}

void outline_box(const CameraFrame& cam, const glm::dvec3& lo, const glm::dvec3& hi, std::vector<ScreenSegment>& out) {
  auto corner = [&](int i) { return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  for (int i = 0; i < 8; ++i)
    for (int axis = 1; axis < 8; axis <<= 1) {
      if (i & axis) continue;  // each edge once: from the corner with that axis bit clear
      auto a = project_to_screen(cam, corner(i)), b = project_to_screen(cam, corner(i | axis));
      if (a && b) out.push_back({*a, *b});
    }
}

void outline_sphere(const CameraFrame& cam, const glm::dvec3& centre, double radius, std::vector<ScreenSegment>& out) {
  constexpr int kSides = 48;
  std::vector<glm::dvec3> circle(kSides);
  for (int i = 0; i < kSides; ++i) {
    double a = 2 * std::numbers::pi * i / kSides;
    circle[i] = centre + radius * (std::cos(a) * cam.right + std::sin(a) * cam.up);
  }
  outline_polygon(cam, circle, out);
}

void outline_primitive(const Scene& scene, const CameraFrame& cam, uint32_t prim, std::vector<ScreenSegment>& out) {
  if (prim < scene.triangles.size()) {
    const Triangle& t = scene.triangles[prim];
    glm::dvec3 p[3] = {scene.positions[t.v[0]], scene.positions[t.v[1]], scene.positions[t.v[2]]};
    outline_polygon(cam, p, out);
  } else if (const Sphere* s = scene.sphere_of(prim)) {
    outline_sphere(cam, glm::dvec3(s->center), s->radius, out);
  } else if (const AnalyticShape* shape = scene.analytic_of(prim)) {
    geometry::Box3 box = shape_box(*shape);  // a torus, cylinder or capsule: its box
    outline_box(cam, box.lo, box.hi, out);
  }
}

}  // namespace rastray
