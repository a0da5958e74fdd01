// A cube shadow map for a point light: six 90-degree depth images rendered by the same rasterizer.
#pragma once
#include <array>
#include <vector>

#include "common/camera.h"
#include "common/framebuffer.h"
#include "raster/raster_triangles.h"

namespace rastray::raster {

class CubeShadowMap {
 public:
  CubeShadowMap(const std::vector<RasterTriangle>& triangles, glm::dvec3 light, double scene_radius, int size,
                int threads, Counters& counters);
  // Is `point` lit? Its depth along the face axis against the stored depth, with a relative bias.
  bool lit(const glm::dvec3& point, double bias) const;

 private:
  glm::dvec3 light_;
  int size_;
  std::array<CameraFrame, 6> faces_;
  std::array<std::vector<float>, 6> depth_;
};

}  // namespace rastray::raster
