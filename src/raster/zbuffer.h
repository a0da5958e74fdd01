// The fast rasterizer's pixel loop: screen triangles binned into tiles, edge functions, z-buffer.
#pragma once
#include <vector>

#include "common/camera.h"
#include "common/framebuffer.h"
#include "raster/raster_triangles.h"
#include "raster/triangle_setup.h"

namespace rastray::raster {

// The visibility buffer: per pixel the closest depth, which RasterTriangle, and its barycentrics.
struct VisibilityBuffer {
  int width = 0, height = 0;
  std::vector<double> depth;      // eye depth, +inf where empty
  std::vector<uint32_t> source;   // RasterTriangle index, kNoPrim where empty
  std::vector<glm::dvec2> bary;   // (b1, b2) of the RasterTriangle; empty when depth_only
};

// Draws `triangles` as seen by `view` (near clip, tiles, top-left rule, z-buffer with ties to the lower
// primitive id). depth_only skips the barycentrics (shadow maps).
VisibilityBuffer rasterize(const std::vector<RasterTriangle>& triangles, const CameraFrame& view, int threads,
                           bool depth_only, Counters& counters);

}  // namespace rastray::raster
