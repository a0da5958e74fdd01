// The probe: what each loop computed at one pixel, recomputed for that pixel alone (cheap: one pixel's
// work) from the scene and camera the panel's frame was rendered with.
//   rasterizer (fast): the screen triangles whose edge functions cover the pixel centre, the three edge
//     values (opposite vertex 0, 1, 2, scaled so inside >= 0), the perspective-correct depth and barycentrics;
//   ray-testing loops (raytrace, raytrace-naive, raster-naive): the closest hit t, its barycentrics and depth,
//     and how many primitives (and BVH nodes) the ray was tested against.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <glm/glm.hpp>

#include "common/image/framebuffer.h"
#include "common/shading/render_options.h"
#include "common/scene/scene.h"

namespace rastray::raytrace {
class Bvh;
}
namespace rastray {
struct RasterTriangle;
}

namespace rastray::viewer {

struct EdgeProbe {          // the fast rasterizer at one pixel centre
  uint32_t prim = kNoPrim;
  int64_t triangle = -1;    // index among the rasterizer's triangles (a tessellated sphere is many)
  glm::dvec2 screen[3];     // its screen vertices (after near clipping), pixels, y down
  double edge[3] = {0, 0, 0};
  bool tie_inside[3] = {false, false, false};  // top-left rule: does an edge value of 0 count on edge i
  double depth = 0;
  glm::dvec2 bary{0};
  int covering = 0;         // screen triangles covering this centre (each a depth test)
  int subpixel_bits = 0;    // fixed-point edges: the edge values are in units of 2^-2bits px^2 (0: pixels^2)
};

struct RayProbe {           // a ray-testing loop at one pixel
  bool hit = false;
  uint32_t prim = kNoPrim;
  double t = 0, depth = 0;
  glm::dvec2 bary{0};
  uint64_t primitives_tested = 0;
  uint64_t nodes_visited = 0;  // BVH nodes (the fast raycaster)
};

struct PixelProbe {
  int x = -1, y = -1;
  std::string renderer;
  // What the frame holds there.
  float depth = kNoDepth;
  uint32_t prim = kNoPrim;
  glm::vec3 color{0};
  // What the loop computed there, recomputed.
  std::optional<EdgeProbe> edges;
  std::optional<RayProbe> ray;
  std::string note;  // e.g. why nothing could be recomputed
};

class Prober {
 public:
  Prober();
  ~Prober();
  // The probe of `renderer`'s `frame`, rendered from `scene` with `options`, at pixel (x, y).
  PixelProbe probe(const std::string& renderer, const std::shared_ptr<const Scene>& scene,
                   const RenderOptions& options, const FrameBuffer& frame, int x, int y);

 private:
  EdgeProbe probe_edges(const Scene& scene, const RenderOptions& options, uint32_t frame_prim, int x, int y);
  RayProbe probe_ray(const Scene& scene, const RenderOptions& options, bool use_bvh, int x, int y);
  const std::vector<RasterTriangle>& raster_triangles_for(const std::shared_ptr<const Scene>& scene,
                                                                  const RenderOptions& options);
  const raytrace::Bvh& bvh_for(const std::shared_ptr<const Scene>& scene);

  // Caches, keyed by the scene object (each camera change makes a new one).
  std::shared_ptr<const Scene> triangles_scene_;
  int triangles_sphere_segments_ = -1;
  std::unique_ptr<std::vector<RasterTriangle>> triangles_;
  std::shared_ptr<const Scene> bvh_scene_;
  std::unique_ptr<raytrace::Bvh> bvh_;
};

}  // namespace rastray::viewer
