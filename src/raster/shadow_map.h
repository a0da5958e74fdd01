// A cube shadow map for a point light: six 90-degree depth images rendered by the same rasterizer.
#pragma once
#include <array>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/shading/drawn_triangles.h"
#include "common/util/uninitialized.h"
#include "raster/pixel_walk.h"

namespace rastray::raster {

// The six face cameras of a cube map around a light, and which texel a lookup reads in them.
class CubeFaces {
 public:
  CubeFaces(glm::dvec3 light, double scene_radius, int size);
  // Where a lookup of `point` (unit geometric normal `normal`) reads: the point pushed off the surface by
  // `normal_offset` texels along the normal, towards the light; the face whose axis is the largest component
  // of the direction to it; the texel there; and the pushed point's depth along the face axis.
  struct Texel {
    int face = -1;  // -1: the pushed point is not in front of its face (nothing is read: lit)
    int x = 0, y = 0;
    double depth = 0;  // the depth compared
    double offset = 0;  // how far the point was pushed (world units)
  };
  Texel texel(const glm::dvec3& point, const glm::dvec3& normal, double normal_offset) const;

  glm::dvec3 light() const { return light_; }
  int size() const { return size_; }
  const CameraFrame& camera(int face) const { return cameras_[size_t(face)]; }

 private:
  glm::dvec3 light_;
  int size_;
  std::array<CameraFrame, 6> cameras_;
};

// Per face the texels a map renders and keeps; an empty rectangle (x1 < x0): none (the face reads as lit).
using FaceRects = std::array<PixelRect, 6>;
FaceRects whole_faces(int size);
inline bool empty(const PixelRect& r) { return r.x1 < r.x0 || r.y1 < r.y0; }

// The faces (bit f) with some triangle in view within rects[f]: the only faces a CubeShadowMap keeps texels of (the
// others read as lit). One pass over the triangles, stopping once every face has one: for the memory estimate.
uint8_t faces_in_view(const std::vector<RasterTriangle>& triangles, const CubeFaces& faces, const FaceRects& rects);

class CubeShadowMap {
 public:
  // Every texel of every face.
  CubeShadowMap(const std::vector<RasterTriangle>& triangles, glm::dvec3 light, double scene_radius, int size,
                int threads, Counters& counters);
  // Only the texels of rects[f] on face f (a scissor: each texel kept holds the depth the whole face holds).
  CubeShadowMap(const std::vector<RasterTriangle>& triangles, const CubeFaces& faces, const FaceRects& rects,
                int threads, Counters& counters);
  // One lookup, as the probe shows it: the face and texel read, the depth stored there and the depth compared.
  struct Lookup {
    int face = -1;  // -1: nothing in that face's view, the point behind it, or its texel not kept (lit)
    int x = 0, y = 0;  // the texel
    double stored = 0, compared = 0;  // the map's depth there; the looked-up point's depth along the face axis
    double offset = 0;  // how far the point was pushed along the normal (world units)
    bool lit = true;
  };
  // Is `point` (with unit geometric normal `normal`) lit? Its depth along the face axis against the stored
  // depth, with a relative bias, looked up from the point pushed off the surface by `normal_offset` texels
  // along the normal (the texel's footprint then no longer reaches back into the surface at grazing light).
  // The point in double: as a float it is up to 0.5 off at 1e7 from the origin (docs/stiff_cases.md, case 15).
  Lookup lookup(const glm::dvec3& point, const glm::dvec3& normal, double bias, double normal_offset) const;
  bool lit(const glm::dvec3& point, const glm::dvec3& normal, double bias, double normal_offset) const {
    return lookup(point, normal, bias, normal_offset).lit;
  }
  // The texels kept of face f, and how many there are on all faces.
  const PixelRect& kept(int face) const { return rects_[size_t(face)]; }
  size_t texels_kept() const;

 private:
  CubeFaces faces_;
  FaceRects rects_;
  std::array<std::vector<float, Uninitialized<float>>, 6> depth_;  // rects_[f]'s texels; empty: nothing in view
};

}  // namespace rastray::raster
