// Triangle setup: eye space, clipping against the near plane, projection to the screen, edge functions.
#pragma once
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "common/scene/camera.h"
#include "common/shading/drawn_triangles.h"
#include "raster/pixel_rules.h"

namespace rastray::raster {

// A triangle on the screen, ready for the pixel loop. 152 bytes (a million-triangle mesh sets up a million
// of these): only what the pixel loop reads, no field wider than it needs.
struct ScreenTriangle {
  glm::dvec2 s[3];  // screen position of each vertex (x right, y down, pixels)
  double inv_depth[3];  // 1 / eye depth of each vertex: interpolates linearly on the screen
  glm::dvec2 source_bary[3];  // each vertex's barycentrics (b1, b2) in the RasterTriangle (clipping makes new ones)
  uint32_t source = 0;  // index into the RasterTriangle list
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // pixel bounding box, clamped to the screen, inclusive
  int8_t sign = 1;  // +1 or -1 so that inside is positive whatever the winding
  bool tie_inside[3];  // edge i (opposite vertex i): does a pixel centre exactly on it count?
  // Edge i lies on the source triangle's edge world_edge[i] % 3 (opposite that vertex; + 3 when it runs the
  // other way), or -1 (the near plane's cut, a clipped quad's diagonal, or no exact decisions wanted).
  int8_t world_edge[3];
  // |edge value| <= edge_bound: the projection's rounding could give the value the wrong sign, so the pixel
  // loop asks the raycaster's exact question instead (zbuffer.h, edges_decided_exactly).
  float edge_bound;
};
static_assert(sizeof(ScreenTriangle) == 152, "ScreenTriangle is meant to stay compact");

// The world endpoints (a, b) of screen edge i's source edge, in the screen edge's direction (from vertex
// i + 1 to vertex i + 2). Only for world_edge[i] >= 0.
inline void world_edge_points(const ScreenTriangle& t, const RasterTriangle& source, int i, glm::dvec3& a,
                              glm::dvec3& b) {
  const int k = t.world_edge[i] % 3;
  a = source.p[(k + 1) % 3];
  b = source.p[(k + 2) % 3];
  if (t.world_edge[i] >= 3) std::swap(a, b);
}

// Clips triangle `index` against the near plane and projects it: 0, 1 or 2 screen triangles.
// Triangles of zero screen area or entirely off screen give none. `rules` (edge_arithmetic.h): fixed-point
// edges snap the screen vertices to their grid first; top-left off lets an edge value of 0 count on every edge.
int setup_triangle(const RasterTriangle& tri, uint32_t index, const CameraFrame& view, ScreenTriangle out[2],
                   const PixelRules& rules = {});

// Edge function of the directed edge a -> b at p: twice the signed area of (a, b, p). Evaluated from the
// lexicographically smaller endpoint, so the two triangles sharing an edge get exactly opposite values:
// no pixel centre is lost or drawn twice between them (with the tie rule below).
inline double edge_function(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  if (a.x < b.x || (a.x == b.x && a.y < b.y)) return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  return -((a.x - b.x) * (p.y - b.y) - (a.y - b.y) * (p.x - b.x));
}

// Coverage of pixel centre p: the three edge values (opposite vertex 0, 1, 2), scaled so inside is >= 0.
struct Coverage {
  double e[3];
  bool inside;
};
inline Coverage coverage(const ScreenTriangle& t, const glm::dvec2& p) {
  Coverage c;
  const double sign = t.sign;
  c.e[0] = sign * edge_function(t.s[1], t.s[2], p);
  c.e[1] = sign * edge_function(t.s[2], t.s[0], p);
  c.e[2] = sign * edge_function(t.s[0], t.s[1], p);
  c.inside = true;
  for (int i = 0; i < 3; ++i) c.inside = c.inside && (c.e[i] > 0 || (c.e[i] == 0 && t.tie_inside[i]));
  return c;
}

// Perspective-correct interpolation at a covered pixel: eye depth and barycentrics (b1, b2) of the source.
struct Interpolated {
  double depth;
  glm::dvec2 bary;
};
inline Interpolated interpolate(const ScreenTriangle& t, const Coverage& c) {
  double sum = c.e[0] + c.e[1] + c.e[2];
  double w[3], inv_depth = 0;
  for (int i = 0; i < 3; ++i) {
    w[i] = c.e[i] / sum * t.inv_depth[i];  // screen barycentric / depth: linear in screen space
    inv_depth += w[i];
  }
  glm::dvec2 b = (w[0] * t.source_bary[0] + w[1] * t.source_bary[1] + w[2] * t.source_bary[2]) / inv_depth;
  return {1.0 / inv_depth, b};
}

// Affine interpolation (the variant): the screen-space barycentrics weight the attributes directly, so uv and
// normals swim on a surface at an angle; depth stays perspective-correct (1/z is linear on the screen).
inline Interpolated interpolate_affine(const ScreenTriangle& t, const Coverage& c) {
  double sum = c.e[0] + c.e[1] + c.e[2];
  double l[3] = {c.e[0] / sum, c.e[1] / sum, c.e[2] / sum};
  double inv_depth = l[0] * t.inv_depth[0] + l[1] * t.inv_depth[1] + l[2] * t.inv_depth[2];
  glm::dvec2 b = l[0] * t.source_bary[0] + l[1] * t.source_bary[1] + l[2] * t.source_bary[2];
  return {1.0 / inv_depth, b};
}

}  // namespace rastray::raster
