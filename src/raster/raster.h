// Triangle -> pixel: for each primitive, find the pixels it covers; a z-buffer keeps the closest.
#pragma once
#include <memory>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/pixel_probe.h"
#include "common/step/progressive_rows.h"

namespace rastray::raster {

// For each primitive, every pixel runs the same ray test as the naive raycaster (loops swapped);
// shadows too: for each light, for each primitive, for each pixel. Bit-identical to raytrace::render_naive.
FrameBuffer render_naive(const Scene& scene, const RenderOptions& options);
// Screen-space triangles: near-plane clipping, bounding boxes in tiles, edge functions with the top-left
// rule, perspective-correct interpolation, z-buffer; spheres tessellated; shadows from a cube shadow map.
FrameBuffer render_fast(const Scene& scene, const RenderOptions& options);
// render_fast's primary pass alone, what the bench times: the triangle set-up (spheres tessellated) and the
// camera's z-buffer pass, no shadow maps, no shading. Returns the pixels covered.
size_t primary_pass(const Scene& scene, const RenderOptions& options);

// The probe: the fast rasterizer's edge functions at a pixel centre (builds the triangles it draws once).
std::unique_ptr<PixelExplainer> make_edge_explainer(std::shared_ptr<const Scene> scene, const RenderOptions& options);
// render_naive a few rows at a time, for a progressive panel. `scene` must outlive it.
std::unique_ptr<ProgressiveRows> make_naive_rows(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::raster
