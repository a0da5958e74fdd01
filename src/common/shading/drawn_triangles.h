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
// The scene's triangles and the tessellations, refused first (InputError naming --tessellation, --sphere-segments
// or the scene) when they would pass options.memory with the scene and its frame buffers.
std::vector<RasterTriangle> raster_triangles(const Scene& scene, const CameraFrame& cam, const RenderOptions& options);

// A drawn triangle's bytes: the RasterTriangle (88) and, later, what the rasterizer keeps per triangle while it
// draws (the shadow maps' face culling and lists of triangles in view, up to 56); while the tessellations are made,
// a tessellated triangle's share of its mesh instead (vertices and indices at up to twice their size, 72).
// Upper bounds, measured in docs/robustness.md.
inline constexpr uint64_t kRasterTriangleBytes = sizeof(RasterTriangle);
inline constexpr uint64_t kDrawingBytesPerTriangle = 56;
inline constexpr uint64_t kDrawnTriangleBytes = kRasterTriangleBytes + kDrawingBytesPerTriangle;
inline constexpr uint64_t kTessellationBytesPerTriangle = 72;
// What the run holds before it draws: the scene and the frame buffers (frame_limits.h).
uint64_t scene_and_frame_bytes(const Scene& scene);

}  // namespace rastray
