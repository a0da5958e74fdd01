#include "raster/triangle_setup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "raster/edge_arithmetic.h"

namespace rastray::raster {

namespace {

constexpr double kFloatMax = std::numeric_limits<float>::max();

struct ClipVertex {
  glm::dvec3 eye;  // x right, y up, z = depth along the view axis (positive in front)
  glm::dvec3 bary;  // as barycentrics of the source triangle
};

// Sutherland-Hodgman against depth >= near: a triangle becomes a polygon of 0, 3 or 4 vertices.
int clip_near(const ClipVertex in[3], double near_plane, ClipVertex out[4]) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % 3];
    bool a_in = a.eye.z >= near_plane, b_in = b.eye.z >= near_plane;
    if (a_in) out[n++] = a;
    if (a_in != b_in) {
      // Where the edge crosses the plane, computed from its inside end: a neighbour sharing the edge
      // computes the very same point, so clipping opens no crack.
      const ClipVertex& from = a_in ? a : b;
      const ClipVertex& to = a_in ? b : a;
      double t = (near_plane - from.eye.z) / (to.eye.z - from.eye.z);
      ClipVertex c{glm::mix(from.eye, to.eye, t), glm::mix(from.bary, to.bary, t)};
      c.eye.z = near_plane;
      out[n++] = c;
    }
  }
  return n;
}

// The first pixel whose centre (i + 0.5) is >= lo, and the last whose centre is <= hi, on a screen of `pixels`.
// Clamped in double before the conversion: a vertex billions of pixels off screen gives a bound no int holds
// (converting it is undefined behaviour). The results lie in [0, pixels] and [-1, pixels - 1]; NaN gives an
// empty range.
int first_pixel(double lo, int pixels) {
  const double i = std::ceil(lo - 0.5);
  return i >= 0 ? int(std::min(i, double(pixels))) : i < 0 ? 0 : pixels;
}
int last_pixel(double hi, int pixels) {
  const double i = std::floor(hi - 0.5);
  return i <= pixels - 1 ? int(std::max(i, -1.0)) : i > pixels - 1 ? pixels - 1 : -1;
}

// Projects three clipped vertices and fills the edge set-up; false when nothing can be drawn.
bool finish(const ClipVertex v[3], uint32_t index, const CameraFrame& view, const PixelRules& rules,
            ScreenTriangle& t) {
  double sx = view.width * 0.5, sy = view.height * 0.5;
  for (int i = 0; i < 3; ++i) {
    double z = v[i].eye.z;
    // Perspective divide: x / (z tan(fovy/2) aspect) is the normalized device coordinate.
    t.s[i] = {(v[i].eye.x / (z * view.tan_half_fovy * view.aspect) + 1.0) * sx,
              (1.0 - v[i].eye.y / (z * view.tan_half_fovy)) * sy};
    t.inv_depth[i] = 1.0 / z;
    t.source_bary[i] = {v[i].bary.y, v[i].bary.z};  // b0 = 1 - b1 - b2 is never read
  }
  t.source = index;
  const int bits = fixed_bits(rules.edges);
  if (rules.edges == EdgeFunctions::Float) {
    // Float: the vertices held in float, so the box and the tie rule see the points the edge functions see.
    // A vertex beyond float's range (or not finite) cannot be held: such a triangle is not drawn.
    for (glm::dvec2& s : t.s) {
      if (!(std::abs(s.x) <= kFloatMax && std::abs(s.y) <= kFloatMax)) return false;
      s = {double(float(s.x)), double(float(s.y))};
    }
  } else if (bits > 0) {
    // Fixed point: every vertex to the sub-pixel grid (shared vertices snap alike), the area exactly.
    for (glm::dvec2& s : t.s) {
      if (!(std::abs(s.x) * std::ldexp(1.0, bits) < kFixedLimit && std::abs(s.y) * std::ldexp(1.0, bits) < kFixedLimit))
        return false;  // beyond the integers' range (or not finite)
      s = {snap_to_grid(s.x, bits), snap_to_grid(s.y, bits)};
    }
  }
  double area = bits > 0 ? edge_function_fixed(t.s[0], t.s[1], t.s[2], bits) : edge_function(t.s[0], t.s[1], t.s[2]);
  if (area == 0 || !std::isfinite(area)) return false;  // edge-on or degenerate on screen
  t.sign = area > 0 ? 1 : -1;
  for (int i = 0; i < 3; ++i) {
    // Top-left rule as a perturbation of the sample by (+eps, +eps^2): an edge value of exactly zero
    // counts when the nudged sample falls inside, i.e. on left edges and on horizontal top edges.
    glm::dvec2 a = t.s[(i + 1) % 3], b = t.s[(i + 2) % 3];
    double ex = double(t.sign) * (b.x - a.x), ey = double(t.sign) * (b.y - a.y);
    t.tie_inside[i] = !rules.top_left || ey < 0 || (ey == 0 && ex > 0);  // rule off: every zero counts
  }
  double min_x = std::min({t.s[0].x, t.s[1].x, t.s[2].x}), max_x = std::max({t.s[0].x, t.s[1].x, t.s[2].x});
  double min_y = std::min({t.s[0].y, t.s[1].y, t.s[2].y}), max_y = std::max({t.s[0].y, t.s[1].y, t.s[2].y});
  // Pixel centres x + 0.5 inside [min_x, max_x], clamped to the screen (the guard band is the double range).
  t.x0 = first_pixel(min_x, view.width);
  t.x1 = last_pixel(max_x, view.width);
  t.y0 = first_pixel(min_y, view.height);
  t.y1 = last_pixel(max_y, view.height);
  return t.x0 <= t.x1 && t.y0 <= t.y1;
}

}  // namespace

int setup_triangle(const RasterTriangle& tri, uint32_t index, const CameraFrame& view, ScreenTriangle out[2],
                   const PixelRules& rules) {
  ClipVertex v[3];
  const glm::dvec3 corners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 e = view.to_eye(tri.p[i]);
    v[i] = {{e.x, e.y, -e.z}, corners[i]};
  }
  ClipVertex poly[4];
  int n = clip_near(v, view.near_plane, poly);
  if (n < 3) return 0;  // entirely in front of the near plane (behind the eye)
  int made = 0;
  // A fan over the clipped polygon: (0, 1, 2) and, for a quad, (0, 2, 3).
  for (int k = 1; k + 1 < n; ++k) {
    ClipVertex fan[3] = {poly[0], poly[k], poly[k + 1]};
    if (finish(fan, index, view, rules, out[made])) ++made;
  }
  return made;
}

}  // namespace rastray::raster
