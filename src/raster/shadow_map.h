// A cube shadow map for a point light: six 90-degree depth images rendered by the same rasterizer.
#pragma once
#include <array>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/shading/drawn_triangles.h"
#include "common/util/uninitialized.h"

namespace rastray::raster {

class CubeShadowMap {
 public:
  CubeShadowMap(const std::vector<RasterTriangle>& triangles, glm::dvec3 light, double scene_radius, int size,
                int threads, Counters& counters);
  // One lookup, as the probe shows it: the face and texel read, the depth stored there and the depth compared.
  struct Lookup {
    int face = -1;  // -1: nothing in that face's view, or the point behind it (lit)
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

 private:
  glm::dvec3 light_;
  int size_;
  std::array<CameraFrame, 6> faces_;
  std::array<std::vector<float, Uninitialized<float>>, 6> depth_;  // filled in parallel; empty: nothing in view
};

}  // namespace rastray::raster
