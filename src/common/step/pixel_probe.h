// The "why do they differ" probe: what a loop computed at one pixel, recomputed by the loop's own rules.
// Each renderer explains its pixels (raster/raster_probe.cpp, raytrace/raytrace_probe.cpp); the viewer shows it.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "common/image/framebuffer.h"

namespace rastray {

struct EdgeProbe {  // the fast rasterizer at one pixel centre
  uint32_t prim = kNoPrim;
  int64_t triangle = -1;  // index among the rasterizer's triangles (a tessellated sphere is many)
  glm::dvec2 screen[3];  // its screen vertices (after near clipping), pixels, y down
  double edge[3] = {0, 0, 0};
  bool tie_inside[3] = {false, false, false};  // top-left rule: does an edge value of 0 count on edge i
  // Edge i's value was within its rounding bound of 0, so the loop asked the exact question instead (the side
  // of the source edge the pixel's camera ray passes); exact_inside[i] is its answer.
  bool decided_exactly[3] = {false, false, false};
  bool exact_inside[3] = {false, false, false};
  double depth = 0;
  glm::dvec2 bary{0};
  int covering = 0;  // screen triangles covering this centre (each a depth test)
  int subpixel_bits = 0;  // fixed-point edges: the edge values are in units of 2^-2bits px^2 (0: pixels^2)
};

struct RayProbe {  // a ray-testing loop at one pixel
  bool hit = false;
  uint32_t prim = kNoPrim;
  double t = 0, depth = 0;
  glm::dvec2 bary{0};
  uint64_t primitives_tested = 0;
  uint64_t nodes_visited = 0;  // BVH nodes (the fast raycaster)
  bool through_bvh = false;
};

// One light's shadow test at the pixel's surface point: a raycaster's shadow ray, or the rasterizer's
// shadow-map lookup.
struct ShadowProbe {
  int light = 0;
  bool tested = false;  // false: no test was needed (the surface faces away, or the light casts no shadows)
  bool lit = true;
  bool by_ray = false;
  // The shadow ray: its origin, how far that is from the surface point, its t range, the nearest occluder.
  glm::dvec3 origin{0};
  double offset = 0, t_min = 0, t_max = 0, hit_t = 0;
  uint32_t occluder = kNoPrim;
  // The lookup: the cube face and texel, the depth stored there against the point's, the relative bias, and
  // how far the point was pushed along its normal (texels and world units).
  int face = -1, texel_x = 0, texel_y = 0;
  double stored = 0, compared = 0, bias = 0, normal_offset_texels = 0, normal_offset = 0;
};

// What one renderer's loop did at a pixel: its edge functions, or its ray, and its shadow tests.
struct PixelExplanation {
  std::optional<EdgeProbe> edges;
  std::optional<RayProbe> ray;
  std::vector<ShadowProbe> shadows;  // per light, at the surface the pixel shows
};

// Explains pixels of one scene and option set; built once (it may build the renderer's triangles or BVH).
class PixelExplainer {
 public:
  virtual ~PixelExplainer() = default;
  // `frame_prim` is what the frame holds at (x, y): where several triangles cover the centre, the probe
  // shows the one the z-buffer kept.
  virtual PixelExplanation explain(uint32_t frame_prim, int x, int y) const = 0;
};

}  // namespace rastray
