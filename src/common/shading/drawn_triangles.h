// The scene as triangles, in place of each analytic sphere a tessellation: what the fast rasterizer and the GL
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
};

// Tessellation level for a sphere: enough segments that the chords stay within ~0.02 px of the circle.
int sphere_segments(const Sphere& sphere, const CameraFrame& cam, const RenderOptions& options);
std::vector<RasterTriangle> raster_triangles(const Scene& scene, const CameraFrame& cam, const RenderOptions& options);

}  // namespace rastray
