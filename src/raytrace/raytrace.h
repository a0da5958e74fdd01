// Pixel -> triangle: for each pixel, find the closest primitive along its ray; shadows by shadow rays.
#pragma once
#include <memory>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/pixel_probe.h"
#include "common/step/progressive_rows.h"

namespace rastray::raytrace {

// Every pixel tests every primitive and keeps the closest (the lecture's loop).
FrameBuffer render_naive(const Scene& scene, const RenderOptions& options);
// Every pixel walks a BVH (binned SAH), near child first, closest hit.
FrameBuffer render_fast(const Scene& scene, const RenderOptions& options);

// The probe: the pixel's ray against every primitive, or through a BVH (built once).
std::unique_ptr<PixelExplainer> make_naive_explainer(std::shared_ptr<const Scene> scene, const RenderOptions& options);
std::unique_ptr<PixelExplainer> make_fast_explainer(std::shared_ptr<const Scene> scene, const RenderOptions& options);
// render_naive a few rows at a time, for a progressive panel. `scene` must outlive it.
std::unique_ptr<ProgressiveRows> make_naive_rows(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::raytrace
