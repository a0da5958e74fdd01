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

// Which source edge screen edge i (vertex i + 1 to i + 2) lies on: the barycentric both its ends have zero,
// + 3 when it runs against the source edge's direction; -1 when it lies on none (a cut or a diagonal).
int8_t source_edge(const ClipVertex v[3], int i) {
  const ClipVertex &from = v[(i + 1) % 3], &to = v[(i + 2) % 3];
  for (int k = 0; k < 3; ++k) {
    if (from.bary[k] != 0 || to.bary[k] != 0) continue;
    const int head = (k + 2) % 3;  // the source edge runs from vertex k + 1 to vertex k + 2
    return int8_t(to.bary[head] > from.bary[head] ? k : k + 3);
  }
  return -1;
}

// A bound on |edge value - its value on the exactly projected vertices at the raycaster's rounded pixel ray|,
// for the default double edge functions. Each screen vertex is off by at most eps_v pixels: the eye-space
// transform (relative to |p - eye|, scaled by the perspective divide's derivative), the divide and the
// viewport map (relative to |s|); the pixel's ray direction by eps_d (its rounding, in pixels). An edge value
// (b - a) x (p - a) then moves by at most (2 eps_v + 2 eps_d) D + a few roundings of D^2, D the triangle's
// screen extent (|b - a|, |p - a| <= D). 64 units of rounding per term: generous, a loose bound only costs
// exact decisions.
float edge_bound(const ClipVertex v[3], const ScreenTriangle& t, const CameraFrame& view) {
  constexpr double k = 64 * 0x1p-53;
  const double focal = view.height * 0.5 / view.tan_half_fovy;  // pixels per unit at depth 1
  const double frame = double(view.width) + double(view.height);
  double eps_v = 0;
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3& e = v[i].eye;
    const double spread = 1 + (std::abs(e.x) + std::abs(e.y)) / e.z;  // |d s / d eye| times depth, per unit
    const double eye_distance = std::abs(e.x) + std::abs(e.y) + e.z;
    eps_v = std::max(eps_v, eye_distance * focal * spread / e.z + std::abs(t.s[i].x) + std::abs(t.s[i].y) + frame);
  }
  const double eps_d = focal + frame;
  const double extent = std::max({t.s[0].x, t.s[1].x, t.s[2].x}) - std::min({t.s[0].x, t.s[1].x, t.s[2].x}) +
                        std::max({t.s[0].y, t.s[1].y, t.s[2].y}) - std::min({t.s[0].y, t.s[1].y, t.s[2].y});
  const double bound = k * (4 * extent * (eps_v + eps_d) + 8 * extent * extent);
  // Rounded up to float (the loop compares the double edge value with it): never below the double bound.
  const float f = float(bound);
  return double(f) >= bound ? f : std::nextafter(f, INFINITY);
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
    // Exact decisions only with the rule: they break an exact tie the way the top-left rule does.
    t.world_edge[i] = rules.top_left && bits == 0 && rules.edges == EdgeFunctions::Double ? source_edge(v, i) : -1;
  }
  t.edge_bound = edge_bound(v, t, view);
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
