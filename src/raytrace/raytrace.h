// Pixel -> triangle: for each pixel, find the closest primitive along its ray; shadows by shadow rays.
#pragma once
#include "common/image/framebuffer.h"
#include "common/shading/render_options.h"
#include "common/scene/scene.h"

namespace rastray::raytrace {

// Every pixel tests every primitive and keeps the closest (the lecture's loop).
FrameBuffer render_naive(const Scene& scene, const RenderOptions& options);
// Every pixel walks a BVH (binned SAH), near child first, closest hit.
FrameBuffer render_fast(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::raytrace
