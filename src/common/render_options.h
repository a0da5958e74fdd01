// Options every renderer understands. Defaults give the robust, agreeing configuration.
#pragma once
#include <string>

#include "common/texture.h"

namespace rastray {

enum class RayTriangleMethod { Watertight, MollerTrumbore, Planar };
enum class Precision { Float, Double };

struct RenderOptions {
  int threads = 0;                   // 0: all cores
  // Shadows: the raycaster starts shadow rays at t = shadow_epsilon (scaled by the hit's magnitude
  // when shadow_epsilon_scaled); the rasterizer's shadow map compares with shadow_bias.
  double shadow_epsilon = 1e-4;
  bool shadow_epsilon_scaled = true;
  double shadow_bias = 2e-3;         // relative to the light-space depth
  int shadow_map_size = 0;           // per cube face side; 0: the frame's larger side, clamped to 256..2048
  int sphere_segments = 0;           // rasterizer's sphere tessellation; 0: chosen from screen size
  RayTriangleMethod ray_triangle = RayTriangleMethod::Watertight;
  Precision precision = Precision::Double;
  TextureFilter texture_filter = TextureFilter::Bilinear;
  int samples_per_pixel = 1;         // 1, 4, 16, 64: an s x s grid; colour is the mean, depth and ids the centre's
  bool progress = false;             // report progress on stderr
};

}  // namespace rastray
