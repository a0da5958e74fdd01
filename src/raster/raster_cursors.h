// The rasterizers as cursors: for each triangle (outer), each pixel it tests (inner). Between steps the frame
// holds every pixel whose depth test has passed so far, shaded as it is written with every light reaching it
// (a preview: shadows come after the loop, in the Finish phase, one step that also shades every pixel again
// as render() does). The cursor keeps a reference to `scene`, which must outlive it.
#pragma once
#include <memory>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/loop_cursor.h"

namespace rastray::raster {

// Outer: scene primitive (triangle or analytic sphere); inner: every pixel of the screen (the naive loop has
// no bounding box); block: a row of the screen.
std::unique_ptr<LoopCursor> make_naive_cursor(const Scene& scene, const RenderOptions& options);
// Outer: a raster triangle (the scene's triangles, then each sphere's tessellation); inner: a pixel of its
// bounding box, tile by tile as the tiled z-buffer visits them; block: its pixels in one 32x32 tile. One thread.
std::unique_ptr<LoopCursor> make_fast_cursor(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::raster
