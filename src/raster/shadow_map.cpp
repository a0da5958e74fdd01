#include "raster/shadow_map.h"

#include <algorithm>
#include <cmath>

#include "common/shading/cube_shadow_faces.h"
#include "common/util/parallel.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

namespace {
// The texel column (or row) of map coordinate u on a face of `size` texels: floor(u) clamped to the face, in
// double before the conversion (u can be far beyond any int for a point near the face's plane; NaN gives 0).
int texel_index(double u, int size) {
  const double i = std::floor(u);
  return i >= 0 ? int(std::min(i, double(size - 1))) : 0;
}

// The part of a face's view a rectangle of its texels sees: x / depth and y / depth (eye space, in units of
// the face's half width) between these bounds, widened by a texel on every side (clamped to the face).
struct Window {
  double x_lo = -1, x_hi = 1, y_lo = -1, y_hi = 1;
};
Window window(const PixelRect& r, int size) {
  const double texel = 2.0 / size;
  return {std::max(-1.0, r.x0 * texel - 1 - texel), std::min(1.0, (r.x1 + 1) * texel - 1 + texel),
          std::max(-1.0, 1 - (r.y1 + 1) * texel - texel), std::min(1.0, 1 - r.y0 * texel + texel)};
}

// Is the triangle certainly outside this face's window: all three vertices behind its near plane, or all
// beyond one side of it (by a margin far above rounding)? The set-up would clip it away or find its box off
// the window's texels, so culling it here changes no depth kept and no counter but the culled count.
bool outside_face(const RasterTriangle& t, const CameraFrame& view, const Window& w) {
  constexpr double kMargin = 1e-6;
  const double kx = view.tan_half_fovy * view.aspect, ky = view.tan_half_fovy;
  const double right_x = (w.x_hi + kMargin) * kx, left_x = (w.x_lo - kMargin) * kx;
  const double top_y = (w.y_hi + kMargin) * ky, bottom_y = (w.y_lo - kMargin) * ky;
  int behind = 0, right = 0, left = 0, top = 0, bottom = 0;
  for (const glm::dvec3& p : t.p) {
    glm::dvec3 e = view.to_eye(p);
    double depth = -e.z;
    behind += depth < view.near_plane;  // the set-up's own near test
    right += e.x > right_x * depth;  // half-spaces through the light: the clipped polygon stays in them too
    left += e.x < left_x * depth;
    top += e.y > top_y * depth;
    bottom += e.y < bottom_y * depth;
  }
  return behind == 3 || right == 3 || left == 3 || top == 3 || bottom == 3;
}
}  // namespace

CubeFaces::CubeFaces(glm::dvec3 light, double scene_radius, int size) : light_(light), size_(size) {
  double near_plane = 1e-5 * scene_radius, far_plane = 1e30;
  for (int f = 0; f < 6; ++f) cameras_[size_t(f)] = cube_face_camera(light, f, size, near_plane, far_plane);
}

CubeFaces::Texel CubeFaces::texel(const glm::dvec3& surface_point, const glm::dvec3& normal,
                                  double normal_offset) const {
  Texel out;
  glm::dvec3 to_light = light_ - surface_point;
  double distance = glm::length(to_light);
  double side = 2.0 * distance / size_;  // a texel's side at this distance (90-degree faces)
  glm::dvec3 n = glm::dot(normal, to_light) >= 0 ? normal : -normal;
  out.offset = normal_offset * side;
  glm::dvec3 point = surface_point + n * out.offset;
  glm::dvec3 d = point - light_;
  glm::dvec3 a = glm::abs(d);
  // The face whose axis has the largest component of the direction to the point.
  int face = a.x >= a.y && a.x >= a.z ? (d.x > 0 ? 0 : 1) : a.y >= a.z ? (d.y > 0 ? 2 : 3) : (d.z > 0 ? 4 : 5);
  glm::dvec3 e = cameras_[size_t(face)].to_eye(point);
  double depth = -e.z;
  if (depth <= 0) return out;
  out.face = face;
  out.x = texel_index((e.x / depth + 1.0) * 0.5 * size_, size_);
  out.y = texel_index((1.0 - e.y / depth) * 0.5 * size_, size_);
  out.depth = depth;
  return out;
}

FaceRects whole_faces(int size) {
  FaceRects r;
  r.fill(PixelRect{0, 0, size - 1, size - 1});
  return r;
}

uint8_t faces_in_view(const std::vector<RasterTriangle>& triangles, const CubeFaces& faces, const FaceRects& rects) {
  uint8_t wanted = 0, found = 0;
  std::array<Window, 6> windows;
  for (int f = 0; f < 6; ++f) {
    wanted |= uint8_t(!empty(rects[size_t(f)]) << f);
    windows[size_t(f)] = window(rects[size_t(f)], faces.size());
  }
  for (size_t i = 0; i < triangles.size() && found != wanted; ++i)
    for (int f = 0; f < 6; ++f)
      if ((wanted & ~found) >> f & 1 && !outside_face(triangles[i], faces.camera(f), windows[size_t(f)]))
        found |= uint8_t(1 << f);
  return found;
}

CubeShadowMap::CubeShadowMap(const std::vector<RasterTriangle>& triangles, glm::dvec3 light, double scene_radius,
                             int size, int threads, Counters& counters)
    : CubeShadowMap(triangles, CubeFaces(light, scene_radius, size), whole_faces(size), threads, counters) {}

CubeShadowMap::CubeShadowMap(const std::vector<RasterTriangle>& triangles, const CubeFaces& faces,
                             const FaceRects& rects, int threads, Counters& counters)
    : faces_(faces), rects_(rects) {
  // Face culling: each face rasterizes only the triangles in its frustum (a mesh in front of the light is
  // in one or two of the six), and a face with none is simply empty. One pass over the triangles tests
  // all six faces (bit f: outside face f), then one pass lists each face's triangles in view, in order.
  // A face with no texels to keep counts as one with nothing in view.
  uint8_t skipped = 0;
  for (int f = 0; f < 6; ++f) skipped |= uint8_t(empty(rects_[size_t(f)]) << f);
  std::array<Window, 6> windows;
  for (int f = 0; f < 6; ++f) windows[size_t(f)] = window(rects_[size_t(f)], faces_.size());
  std::vector<uint8_t> outside(triangles.size());
  parallel_for(triangles.size(), 8192, threads, [&](size_t b, size_t e, int) {
    for (size_t i = b; i < e; ++i) {
      uint8_t bits = skipped;
      for (int f = 0; f < 6; ++f)
        if (!(skipped >> f & 1)) bits |= uint8_t(outside_face(triangles[i], faces_.camera(f), windows[size_t(f)]) << f);
      outside[i] = bits;
    }
  });
  std::array<std::vector<uint32_t>, 6> in_view;
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int f = 0; f < 6; ++f)
      if (!(outside[i] >> f & 1)) in_view[size_t(f)].push_back(uint32_t(i));
  for (int f = 0; f < 6; ++f) {
    // A face with nothing in view keeps no texels at all: lookup() reads an empty face as depth +inf (lit).
    if (in_view[size_t(f)].empty()) {
      counters.triangles_culled += triangles.size();
      rects_[size_t(f)] = PixelRect{0, 0, -1, -1};
      continue;
    }
    DrawJob job{triangles, faces_.camera(f), threads, true};
    job.scissor = &rects_[size_t(f)];
    VisibilityBuffer vb = rasterize(job, counters, &in_view[size_t(f)]);  // the rest: culled
    rects_[size_t(f)] = {vb.x0, vb.y0, vb.x0 + vb.width - 1, vb.y0 + vb.height - 1};  // within the face
    const size_t texels = vb.depth.size();
    std::vector<float, Uninitialized<float>>& depth = depth_[size_t(f)];
    depth.resize(texels);
    parallel_for(texels, 65536, threads, [&](size_t b, size_t e, int) {
      std::copy(vb.depth.begin() + b, vb.depth.begin() + e, depth.begin() + b);  // double to float
    });
  }
}

size_t CubeShadowMap::texels_kept() const {
  size_t n = 0;
  for (const auto& d : depth_) n += d.size();
  return n;
}

CubeShadowMap::Lookup CubeShadowMap::lookup(const glm::dvec3& surface_point, const glm::dvec3& normal, double bias,
                                            double normal_offset) const {
  Lookup out;
  const CubeFaces::Texel t = faces_.texel(surface_point, normal, normal_offset);
  out.offset = t.offset;
  if (t.face < 0 || depth_[size_t(t.face)].empty()) return out;  // nothing in this face's view can shadow it
  const PixelRect& r = rects_[size_t(t.face)];
  if (t.x < r.x0 || t.x > r.x1 || t.y < r.y0 || t.y > r.y1) return out;  // a texel not kept (not rendered)
  out.face = t.face;
  out.x = t.x;
  out.y = t.y;
  out.stored = depth_[size_t(t.face)][size_t(t.y - r.y0) * size_t(r.x1 - r.x0 + 1) + size_t(t.x - r.x0)];
  out.compared = t.depth;
  // Biased comparison: the surface's own depth in the map must not shadow it (shadow acne otherwise).
  out.lit = t.depth <= out.stored * (1.0 + bias);
  return out;
}

}  // namespace rastray::raster
