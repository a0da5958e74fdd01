// The raycasters as cursors: for each pixel in scan order (outer), each primitive (naive) or BVH node (fast)
// along its ray (inner). A pixel's shadow rays and shading happen with its last inner step. The cursor keeps
// a reference to `scene`, which must outlive it.
#pragma once
#include <memory>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/loop_cursor.h"

namespace rastray::raytrace {

std::unique_ptr<LoopCursor> make_naive_cursor(const Scene& scene, const RenderOptions& options);
// The BVH is built when the cursor is made, as render_fast builds it.
std::unique_ptr<LoopCursor> make_fast_cursor(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::raytrace
