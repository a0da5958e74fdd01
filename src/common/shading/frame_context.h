// What every loop body needs to know about the frame it draws, worked out once per frame: the scene,
// the options, the camera's frame, the features the scene uses and the ray-triangle test the options
// choose. The loops pass this one object instead of five parameters.
#pragma once
#include <cstdint>

#include "common/geometry/ray_triangle.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/shading/shading.h"

namespace rastray {

struct FrameContext {
  const Scene& scene;
  RenderOptions options;
  CameraFrame cam;
  Features features;
  geometry::RayTriangleTest test;

  FrameContext(const Scene& s, const RenderOptions& o)
      : scene(s), options(o), cam(s.camera), features(s.features()), test{o.ray_triangle, o.precision, o.roots} {}

  int width() const { return scene.camera.width; }
  int height() const { return scene.camera.height; }
  uint32_t primitives() const { return uint32_t(scene.primitive_count()); }
  size_t index(int x, int y) const { return size_t(y) * size_t(width()) + size_t(x); }
};

// A raycasting worker's pixel output and scratch: the frame it writes, its counts, the lights a point sees.
struct PixelWork {
  FrameBuffer& frame;
  Counters& counters;
  std::vector<float>& visible;  // visible[l]: 1 when light l reaches the point, 0 when it is occluded
};

}  // namespace rastray
