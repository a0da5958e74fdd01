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

// Is the triangle certainly outside this face's view: all three vertices behind its near plane, or all
// beyond one side of its frustum (by a relative margin, far above rounding)? The set-up would clip it away
// or find its box off screen, so culling it here changes no depth and no counter but the culled count.
bool outside_face(const RasterTriangle& t, const CameraFrame& view) {
  constexpr double kMargin = 1 + 1e-6;
  const double kx = view.tan_half_fovy * view.aspect * kMargin, ky = view.tan_half_fovy * kMargin;
  int behind = 0, right = 0, left = 0, top = 0, bottom = 0;
  for (const glm::dvec3& p : t.p) {
    glm::dvec3 e = view.to_eye(p);
    double depth = -e.z;
    behind += depth < view.near_plane;  // the set-up's own near test
    right += e.x > kx * depth;  // half-spaces: the clipped polygon stays in them too
    left += e.x < -kx * depth;
    top += e.y > ky * depth;
    bottom += e.y < -ky * depth;
  }
  return behind == 3 || right == 3 || left == 3 || top == 3 || bottom == 3;
}
}  // namespace

CubeShadowMap::CubeShadowMap(const std::vector<RasterTriangle>& triangles, glm::dvec3 light, double scene_radius,
                             int size, int threads, Counters& counters)
    : light_(light), size_(size) {
  double near_plane = 1e-5 * scene_radius, far_plane = 1e30;
  for (int f = 0; f < 6; ++f) faces_[f] = cube_face_camera(light, f, size, near_plane, far_plane);
  // Face culling: each face rasterizes only the triangles in its frustum (a mesh in front of the light is
  // in one or two of the six), and a face with none is simply empty. One pass over the triangles tests
  // all six faces (bit f: outside face f), then one pass lists each face's triangles in view, in order.
  std::vector<uint8_t> outside(triangles.size());
  parallel_for(triangles.size(), 8192, threads, [&](size_t b, size_t e, int) {
    for (size_t i = b; i < e; ++i) {
      uint8_t bits = 0;
      for (int f = 0; f < 6; ++f) bits |= uint8_t(outside_face(triangles[i], faces_[f]) << f);
      outside[i] = bits;
    }
  });
  std::array<std::vector<uint32_t>, 6> in_view;
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int f = 0; f < 6; ++f)
      if (!(outside[i] >> f & 1)) in_view[f].push_back(uint32_t(i));
  for (int f = 0; f < 6; ++f) {
    // A face with nothing in view keeps no texels at all: lit() reads an empty face as depth +inf (lit).
    if (in_view[f].empty()) {
      counters.triangles_culled += triangles.size();
      continue;
    }
    const size_t texels = size_t(size) * size;
    depth_[f].resize(texels);
    VisibilityBuffer vb = rasterize({triangles, faces_[f], threads, true}, counters, &in_view[f]);  // the rest: culled
    parallel_for(texels, 65536, threads, [&](size_t b, size_t e, int) {
      std::copy(vb.depth.begin() + b, vb.depth.begin() + e, depth_[f].begin() + b);  // double to float
    });
  }
}

CubeShadowMap::Lookup CubeShadowMap::lookup(const glm::dvec3& surface_point, const glm::dvec3& normal, double bias,
                                            double normal_offset) const {
  Lookup out;
  glm::dvec3 to_light = light_ - surface_point;
  double distance = glm::length(to_light);
  double texel = 2.0 * distance / size_;  // a texel's side at this distance (90-degree faces)
  glm::dvec3 n = glm::dot(normal, to_light) >= 0 ? normal : -normal;
  out.offset = normal_offset * texel;
  glm::dvec3 point = surface_point + n * out.offset;
  glm::dvec3 d = point - light_;
  glm::dvec3 a = glm::abs(d);
  // The face whose axis has the largest component of the direction to the point.
  int face = a.x >= a.y && a.x >= a.z ? (d.x > 0 ? 0 : 1) : a.y >= a.z ? (d.y > 0 ? 2 : 3) : (d.z > 0 ? 4 : 5);
  if (depth_[face].empty()) return out;  // nothing in this face's view can shadow the point
  const CameraFrame& f = faces_[face];
  glm::dvec3 e = f.to_eye(point);
  double depth = -e.z;
  if (depth <= 0) return out;
  out.face = face;
  out.x = texel_index((e.x / depth + 1.0) * 0.5 * size_, size_);
  out.y = texel_index((1.0 - e.y / depth) * 0.5 * size_, size_);
  out.stored = depth_[face][size_t(out.y) * size_ + out.x];
  out.compared = depth;
  // Biased comparison: the surface's own depth in the map must not shadow it (shadow acne otherwise).
  out.lit = depth <= out.stored * (1.0 + bias);
  return out;
}

}  // namespace rastray::raster
