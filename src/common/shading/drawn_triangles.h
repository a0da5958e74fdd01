// The scene as triangles, in place of each analytic sphere, torus, cylinder and capsule a tessellation: what the fast rasterizer and the GL
// reference draw (shared, so the reference does not stand on a renderer it judges).
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray {

struct RasterTriangle {
  glm::dvec3 p[3];  // world space
  uint32_t prim;  // the primitive id it draws (a sphere's triangles all carry the sphere's id)
  int sphere = -1;  // >= 0: a tessellated sphere's triangle
  int analytic = -1;  // >= 0: a tessellated torus's, cylinder's or capsule's (Scene::analytic)
  bool tessellated() const { return sphere >= 0 || analytic >= 0; }
};

// Tessellation level for a sphere: enough segments that the chords stay within ~0.02 px of the circle.
int sphere_segments(const Sphere& sphere, const CameraFrame& cam, const RenderOptions& options);
// The same for an analytic shape (segments around its axis): within ~0.02 px, or options.tessellation.
int analytic_segments(const AnalyticShape& shape, const CameraFrame& cam, const RenderOptions& options);
std::vector<RasterTriangle> raster_triangles(const Scene& scene, const CameraFrame& cam, const RenderOptions& options);

}  // namespace rastray
