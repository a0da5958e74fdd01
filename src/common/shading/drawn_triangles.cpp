#include "common/shading/drawn_triangles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/image/frame_limits.h"
#include "common/scene/analytic_meshes.h"
#include "common/scene/analytic_shape.h"
#include "common/scene/scene_memory.h"
#include "common/scene/shapes.h"
#include "common/util/huge_pages.h"

namespace rastray {

namespace {
// Segments around a circle of `radius` whose nearest point is `distance` from the eye, for chords within
// 0.02 px on screen, clamped to 16..512.
int circle_segments(double radius, double distance, const CameraFrame& cam) {
  distance = std::max(distance, 1e-6);
  double radius_px = radius / distance / cam.tan_half_fovy * cam.height * 0.5;
  // Chord sagitta r (1 - cos(pi/n)) ~ r pi^2 / (2 n^2) <= 0.02 px  =>  n >= pi sqrt(r / 0.04).
  // Clamped in double before the conversion: a sphere seen through a tiny fovy is astronomically many pixels
  // across (or inf, NaN), beyond any int.
  double n = std::ceil(std::numbers::pi * std::sqrt(std::max(radius_px, 1.0) / 0.04));
  return n >= 16 ? int(std::min(n, 512.0)) : n < 16 ? 16 : 512;
}
}  // namespace

int sphere_segments(const Sphere& sphere, const CameraFrame& cam, const RenderOptions& options) {
  if (options.sphere_segments > 0) return options.sphere_segments;
  if (options.tessellation > 0) return options.tessellation;
  return circle_segments(sphere.radius, glm::length(glm::dvec3(sphere.center) - cam.eye) - sphere.radius, cam);
}

int analytic_segments(const AnalyticShape& shape, const CameraFrame& cam, const RenderOptions& options) {
  if (options.tessellation > 0) return options.tessellation;
  // The circle around the axis is the shape's widest (the torus's big circle, the cylinder's rim), seen from
  // the nearest corner of its box: its sagitta is the largest on screen.
  geometry::Box3 box = shape_box(shape);
  glm::dvec3 nearest = glm::clamp(cam.eye, box.lo, box.hi);
  double radius = 0.5 * glm::length(box.hi - box.lo);
  return circle_segments(radius, glm::length(nearest - cam.eye), cam);
}

uint64_t scene_and_frame_bytes(const Scene& scene) {
  return bytes_plus(scene_bytes(scene), frame_bytes(scene.camera.width, scene.camera.height));
}

namespace {
// Refuses the tessellations before they are made when the triangles to draw would pass the budget; the message
// names the option that chose the level, or the scene when the level is automatic.
void check_drawn_memory(const Scene& scene, const CameraFrame& cam, const RenderOptions& options) {
  if (!options.memory.limited()) return;
  uint64_t tessellated = 0;
  for (const Sphere& sp : scene.spheres) tessellated += shapes::uv_sphere_triangles(sphere_segments(sp, cam, options));
  for (const AnalyticShape& shape : scene.analytic)
    tessellated += shapes::analytic_mesh_triangles(shape, analytic_segments(shape, cam, options));
  const uint64_t drawn = scene.triangles.size() + tessellated;
  const uint64_t need = bytes_plus(
      bytes_times(drawn, kRasterTriangleBytes),
      std::max(bytes_times(tessellated, kTessellationBytesPerTriangle), bytes_times(drawn, kDrawingBytesPerTriangle)));
  const std::string shapes = std::to_string(scene.analytic.size()) + " tori, cylinders and capsules";
  const std::string spheres = std::to_string(scene.spheres.size()) + " spheres";
  std::string who = tessellated > 0 ? "the scene with its automatic tessellations" : "the scene";
  if (options.sphere_segments > 0 && !scene.spheres.empty() && (scene.analytic.empty() || options.tessellation == 0))
    who = "--sphere-segments " + std::to_string(options.sphere_segments) + " with " + spheres;
  else if (options.tessellation > 0)
    who = "--tessellation " + std::to_string(options.tessellation) + " with " +
          (scene.analytic.empty()                                 ? spheres
           : options.sphere_segments > 0 || scene.spheres.empty() ? shapes
                                                                  : shapes + " and " + spheres);
  options.memory.check(need, who, "of triangles to draw (" + std::to_string(drawn) + " of them)",
                       scene_and_frame_bytes(scene));
}
}  // namespace

std::vector<RasterTriangle> raster_triangles(const Scene& scene, const CameraFrame& cam, const RenderOptions& options) {
  check_drawn_memory(scene, cam, options);
  // The spheres' tessellations first, so the output is allocated once at its size (and on huge pages).
  std::vector<MeshData> spheres;
  size_t count = scene.triangles.size();
  for (const Sphere& sp : scene.spheres) {
    spheres.push_back(shapes::uv_sphere(glm::dvec3(sp.center), sp.radius, sphere_segments(sp, cam, options)));
    count += spheres.back().triangles.size();
  }
  std::vector<MeshData> analytic;
  for (const AnalyticShape& shape : scene.analytic) {
    analytic.push_back(shapes::analytic_mesh(shape, analytic_segments(shape, cam, options)));
    count += analytic.back().triangles.size();
  }
  std::vector<RasterTriangle> out;
  reserve_on_huge_pages(out, count);
  for (uint32_t t = 0; t < scene.triangles.size(); ++t) {
    const Triangle& tri = scene.triangles[t];
    out.push_back({{scene.positions[tri.v[0]], scene.positions[tri.v[1]], scene.positions[tri.v[2]]}, t, -1});
  }
  for (size_t s = 0; s < spheres.size(); ++s)
    for (const glm::uvec3& t : spheres[s].triangles)
      out.push_back({{spheres[s].positions[t.x], spheres[s].positions[t.y], spheres[s].positions[t.z]},
                     scene.sphere_prim(s),
                     int(s)});
  for (size_t a = 0; a < analytic.size(); ++a)
    for (const glm::uvec3& t : analytic[a].triangles)
      out.push_back({{analytic[a].positions[t.x], analytic[a].positions[t.y], analytic[a].positions[t.z]},
                     scene.analytic_prim(a),
                     -1,
                     int(a)});
  return out;
}

}  // namespace rastray
