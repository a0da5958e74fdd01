// The known-bug students: the starter kit's loops (examples/student/cpp/student.cpp) with exactly one classic
// mistake each, chosen at compile time (tests/grade/CMakeLists.txt builds one program per mistake):
//   STUDENT_BUG = none | y_flip | half_pixel | no_top_left | affine | float_depth | int24_depth | shadow_acne |
//                 last_hit | no_depth_write | no_near_clip | back_face_culled | float_edges
// `rastray grade` must name each one's mistake as the main cause and find none in the correct one
// (tests/grade/known_bugs.py). The mistakes are the ones a first-year student writes, not rastray's variants
// copied: where one needs a number rastray also uses (the window depth formula), it is the formula of the
// lecture, written as a student writes it.
#include <cstdio>
#include <cstring>
#include <optional>

#include "scene_io.h"

#ifndef STUDENT_BUG
#define STUDENT_BUG none
#endif
#define BUG_IS(name) (std::strcmp(BUG_NAME(STUDENT_BUG), #name) == 0)
#define BUG_NAME(b) BUG_TEXT(b)
#define BUG_TEXT(b) #b

using namespace student;

namespace {

// The camera ray through image point (px, py); a pixel's centre is (x + 0.5, y + 0.5), y down.
Vec3 ray_direction(const Scene& s, double px, double py) {
  double ndc_x = 2.0 * px / s.width - 1.0;
  double ndc_y = BUG_IS(y_flip) ? 2.0 * py / s.height - 1.0 : 1.0 - 2.0 * py / s.height;  // y_flip: y up
  return s.forward + (ndc_x * s.tan_half_fovy * s.aspect) * s.right + (ndc_y * s.tan_half_fovy) * s.up;
}

bool before(Vec3 a, Vec3 b) { return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z))); }

// Which side of the edge a -> b the ray o + t d passes: det[a - o, b - o, d]. Always computed from the
// lexicographically smaller end, so the two triangles of a shared edge get exactly opposite values: no crack.
double edge_side(Vec3 a, Vec3 b, Vec3 o, Vec3 d) {
  if (before(b, a)) return -dot(b - o, cross(a - o, d));
  return dot(a - o, cross(b - o, d));
}

// The side that decides: exactly zero means the ray meets the edge, and the tie rule then moves d an
// infinitesimal step right, then down (the top-left rule). Only its sign is used, never its size.
double deciding_side(const Scene& s, double side, Vec3 a, Vec3 b, Vec3 o) {
  if (side == 0) side = edge_side(a, b, o, s.right);
  if (side == 0) side = edge_side(a, b, o, -1.0 * s.up);
  return side;
}

struct Hit {
  double t = INFINITY;
  double b[3] = {};  // barycentrics of the three vertices
  int64_t prim = -1;
};

// Triangle `id` against the ray, t in (t_min, t_max).
std::optional<Hit> intersect(const Scene& s, int64_t id, Vec3 o, Vec3 d, double t_min, double t_max) {
  const Triangle& tri = s.triangles[size_t(id)];
  Vec3 n = cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
  double facing = dot(n, d);
  if (facing == 0) return std::nullopt;  // the ray runs in the triangle's plane
  double side[3];
  for (int i = 0; i < 3; ++i) {
    side[i] = edge_side(tri.p[i], tri.p[(i + 1) % 3], o, d);
    if ((deciding_side(s, side[i], tri.p[i], tri.p[(i + 1) % 3], o) > 0) != (facing > 0)) return std::nullopt;
  }
  Hit h;
  h.t = dot(tri.p[0] - o, n) / facing;
  if (!(h.t > t_min && h.t < t_max)) return std::nullopt;
  double sum = side[0] + side[1] + side[2];
  for (int i = 0; i < 3; ++i) h.b[(i + 2) % 3] = side[i] / sum;  // edge i is opposite vertex i + 2
  h.prim = id;
  return h;
}

// Does anything block the segment from p to the light? The shadow ray starts 1e-9 of the way there: far above
// the rounding of p in double, far below any occluder's distance (the convention of the export).
bool blocked(const Scene& s, Vec3 p, const Light& light) {
  Vec3 d = light.position - p;  // t = 1 at the light
  for (size_t k = 0; k < s.triangles.size(); ++k)
    if (intersect(s, int64_t(k), p, d, BUG_IS(shadow_acne) ? 0.0 : 1e-9, 1.0 - 1e-4)) return true;  // acne: no offset
  return false;
}

// Blinn-Phong at the visible point of triangle `prim` with barycentrics b, seen from the eye.
Vec3 shade(const Scene& s, int64_t prim, const double b[3], uint8_t& shadowed) {
  const Triangle& tri = s.triangles[size_t(prim)];
  const Material& m = s.materials[size_t(tri.material)];
  Vec3 p = b[0] * tri.p[0] + b[1] * tri.p[1] + b[2] * tri.p[2];
  Vec3 n = normalize(cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
  Vec3 shading_n = b[0] * tri.n[0] + b[1] * tri.n[1] + b[2] * tri.n[2];
  Vec3 v = normalize(s.eye - p);
  if (dot(n, v) < 0) n = -1.0 * n;  // the normal faces the viewer
  if (dot(shading_n, shading_n) > 0) n = dot(shading_n, n) < 0 ? -1.0 * normalize(shading_n) : normalize(shading_n);
  Vec3 kd = m.diffuse;
  if (m.texture >= 0)
    kd = mul(kd, s.textures[size_t(m.texture)].sample(b[0] * tri.u[0] + b[1] * tri.u[1] + b[2] * tri.u[2],
                                                      b[0] * tri.v[0] + b[1] * tri.v[1] + b[2] * tri.v[2]));
  Vec3 color = mul(s.ambient, kd);
  for (size_t l = 0; l < s.lights.size(); ++l) {
    const Light& light = s.lights[l];
    Vec3 to_light = normalize(light.position - p);
    double n_dot_l = dot(n, to_light);
    if (n_dot_l <= 0) continue;  // the light is behind the surface
    if (light.shadows && blocked(s, p, light)) {
      shadowed |= uint8_t(1u << l);
      continue;
    }
    Vec3 c = n_dot_l * kd;
    if (m.shininess > 0) {
      Vec3 h = normalize(to_light + v);
      c = c + std::pow(std::max(0.0, dot(n, h)), m.shininess) * m.specular;
    }
    color = color + mul(light.color, c);
  }
  return color;
}

void write_pixel(const Scene& s, Frame& f, size_t i, const Hit& h, double depth) {
  f.prim[i] = h.prim;
  f.depth[i] = depth;
  f.shadowed[i] = 0;
  f.color[i] = shade(s, h.prim, h.b, f.shadowed[i]);
}

// ---- the raycaster: for each pixel, for each triangle -------------------------------------------------------
void raytrace(const Scene& s, Frame& f, Trace& trace) {
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const double half = BUG_IS(half_pixel) ? 0.0 : 0.5;  // half_pixel: the pixel's corner
      Vec3 d = ray_direction(s, x + half, y + half);
      double along = dot(d, s.forward);  // eye depth = t * along
      Hit closest;
      for (size_t k = 0; k < s.triangles.size(); ++k) {
        auto h = intersect(s, int64_t(k), s.eye, d, s.near_plane / along, s.far_plane / along);
        bool accepted = h && (BUG_IS(last_hit) || h->t < closest.t);  // last_hit: never compares
        if (accepted) closest = *h;
        trace.event(int64_t(y) * s.width + x, int64_t(k), x, y, int64_t(k), h ? h->t : NAN, accepted);
      }
      if (closest.prim >= 0) write_pixel(s, f, size_t(y) * s.width + x, closest, closest.t * along);
    }
}

// ---- the rasterizer: for each triangle, for each pixel of its box -------------------------------------------
struct ScreenVertex {
  double x, y, depth;
};

ScreenVertex project(const Scene& s, Vec3 p) {
  Vec3 e = p - s.eye;
  double depth = dot(e, s.forward);
  double ndc_x = dot(e, s.right) / depth / (s.tan_half_fovy * s.aspect), ndc_y = dot(e, s.up) / depth / s.tan_half_fovy;
  return {(ndc_x + 1.0) * 0.5 * s.width, (1.0 - ndc_y) * 0.5 * s.height, depth};
}

// A value given at the three vertices as a plane over the screen, c0 + gx (x - x0) + gy (y - y0): equal values
// give exactly that value everywhere (a wall facing the camera has one depth, bit for bit).
struct ScreenPlane {
  double c0, gx, gy, x0, y0;
  ScreenPlane(const ScreenVertex (&v)[3], double c0_, double c1, double c2) : c0(c0_), x0(v[0].x), y0(v[0].y) {
    double ax = v[1].x - v[0].x, ay = v[1].y - v[0].y, bx = v[2].x - v[0].x, by = v[2].y - v[0].y;
    double det = ax * by - ay * bx, d1 = c1 - c0, d2 = c2 - c0;
    gx = (d1 * by - d2 * ay) / det;
    gy = (d2 * ax - d1 * bx) / det;
  }
  double at(double x, double y) const { return c0 + gx * (x - x0) + gy * (y - y0); }
};

// The edge function of a -> b at p, from the lexicographically smaller end (shared edges: opposite values).
double edge(ScreenVertex a, ScreenVertex b, double px, double py) {
  if (BUG_IS(float_edges)) {  // float_edges: single precision, from a as the edge is given (no shared order)
    const float ax = float(a.x), ay = float(a.y), bx = float(b.x), by = float(b.y), fx = float(px), fy = float(py);
    return double((bx - ax) * (fy - ay) - (by - ay) * (fx - ax));
  }
  if (b.x < a.x || (b.x == a.x && b.y < a.y)) return -((a.x - b.x) * (py - b.y) - (a.y - b.y) * (px - b.x));
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// Is p inside the edge? Exactly zero is decided as the point moved right, then down (the top-left rule).
bool inside_edge(double e, ScreenVertex a, ScreenVertex b, double area) {
  if (BUG_IS(no_top_left)) return e == 0 || (e > 0) == (area > 0);  // no_top_left: on the edge counts for both
  if (e == 0) e = -(b.y - a.y);
  if (e == 0) e = b.x - a.x;
  return (e > 0) == (area > 0);
}

// The depth test. float_depth, int24_depth: the window depth z = f/(f-n) (1 - n/d) stored as a float or a
// 24-bit integer; no_depth_write: the stored depth is never written, so it is always the cleared +inf.
bool closer(const Scene& s, double depth, double stored) {
  if (BUG_IS(no_depth_write)) return true;
  if (BUG_IS(float_depth) || BUG_IS(int24_depth)) {
    if (std::isinf(stored)) return true;
    auto window = [&](double d) { return s.far_plane / (s.far_plane - s.near_plane) * (1.0 - s.near_plane / d); };
    if (BUG_IS(float_depth)) return float(window(depth)) < float(window(stored));
    return std::nearbyint(window(depth) * 16777215.0) < std::nearbyint(window(stored) * 16777215.0);
  }
  return depth < stored;  // equal depth: the first drawn, lower id, stays
}

// A triangle that crosses the near plane, drawn by testing every pixel's ray against it from the near plane on:
// the ray test of the raycaster does the clipping (the loop order stays triangle, then pixel).
void rasterize_by_rays(const Scene& s, Frame& f, Trace& trace, size_t k) {
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      Vec3 d = ray_direction(s, x + 0.5, y + 0.5);
      double along = dot(d, s.forward);
      auto h = intersect(s, int64_t(k), s.eye, d, s.near_plane / along, s.far_plane / along);
      if (!h) continue;
      size_t i = size_t(y) * s.width + x;
      bool accepted = closer(s, h->t * along, f.depth[i]);
      if (accepted) write_pixel(s, f, i, *h, h->t * along);
      trace.event(int64_t(k), int64_t(i), x, y, int64_t(k), h->t * along, accepted);
    }
}

// Seen from behind: wound clockwise as seen from the eye (the export's convention: front is counter-clockwise).
bool back_facing(const Scene& s, const Triangle& tri) {
  return dot(cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]), s.eye - tri.p[0]) < 0;
}

void rasterize(const Scene& s, Frame& f, Trace& trace) {
  for (size_t k = 0; k < s.triangles.size(); ++k) {
    const Triangle& tri = s.triangles[k];
    if (BUG_IS(back_face_culled) && back_facing(s, tri)) continue;  // back_face_culled: the scene is two-sided
    ScreenVertex v[3] = {project(s, tri.p[0]), project(s, tri.p[1]), project(s, tri.p[2])};
    if (v[0].depth < s.near_plane || v[1].depth < s.near_plane || v[2].depth < s.near_plane) {
      if (BUG_IS(no_near_clip)) continue;  // no_near_clip: the whole triangle dropped
      if (v[0].depth >= s.near_plane || v[1].depth >= s.near_plane || v[2].depth >= s.near_plane)
        rasterize_by_rays(s, f, trace, k);
      continue;
    }
    double area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) continue;
    const ScreenPlane inv_depth(v, 1.0 / v[0].depth, 1.0 / v[1].depth, 1.0 / v[2].depth);
    int x0 = std::max(0, int(std::floor(std::min({v[0].x, v[1].x, v[2].x})))),
        x1 = std::min(s.width - 1, int(std::ceil(std::max({v[0].x, v[1].x, v[2].x}))));
    int y0 = std::max(0, int(std::floor(std::min({v[0].y, v[1].y, v[2].y})))),
        y1 = std::min(s.height - 1, int(std::ceil(std::max({v[0].y, v[1].y, v[2].y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        double px = x + 0.5, py = y + 0.5, e[3];
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
          e[i] = edge(v[(i + 1) % 3], v[(i + 2) % 3], px, py);  // edge opposite vertex i
          inside = inside && inside_edge(e[i], v[(i + 1) % 3], v[(i + 2) % 3], area);
        }
        if (!inside) continue;
        // Perspective-correct: 1/depth is a plane over the screen, and so are the barycentrics over depth.
        double w[3], sum = 0;
        for (int i = 0; i < 3; ++i) sum += w[i] = e[i] / area / v[i].depth;
        double depth = 1.0 / inv_depth.at(px, py);
        if (BUG_IS(affine)) {  // affine: the screen barycentrics weight the attributes directly
          for (int i = 0; i < 3; ++i) w[i] = e[i] / area;
          sum = 1.0;
        }
        size_t i = size_t(y) * s.width + x;
        bool accepted = closer(s, depth, f.depth[i]);
        if (accepted) {
          Hit h;
          h.prim = int64_t(k);
          for (int j = 0; j < 3; ++j) h.b[j] = w[j] / sum;
          write_pixel(s, f, i, h, depth);
        }
        trace.event(int64_t(k), int64_t(i), x, y, int64_t(k), depth, accepted);
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || (std::strcmp(argv[1], "raster") != 0 && std::strcmp(argv[1], "raytrace") != 0)) {
    std::fprintf(stderr, "usage: %s raster|raytrace EXPORT_DIR OUT_DIR [--trace]\n", argv[0]);
    return 2;
  }
  try {
    Scene s = read_scene(argv[2]);
    std::string out = argv[3];
    Frame f(s.width, s.height, s.background);
    Trace trace;
    if (argc > 4 && std::strcmp(argv[4], "--trace") == 0) trace.out.open(out + "/trace.jsonl"), trace.on = true;
    if (std::strcmp(argv[1], "raster") == 0)
      rasterize(s, f, trace);
    else
      raytrace(s, f, trace);
    write_image(out + "/image.png", f);
    write_prim(out + "/prim.png", f);
    write_depth(out + "/depth.pfm", f);
    write_shadow(out + "/shadow.png", f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "student: %s\n", e.what());
    return 1;
  }
  return 0;
}
