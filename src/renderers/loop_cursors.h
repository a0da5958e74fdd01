// The stepping cursor (common/step/loop_cursor.h) of a renderer, by the renderer's name: for `rastray step` and the viewer.
#pragma once
#include <memory>
#include <string>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/loop_cursor.h"

namespace rastray {

// Does this renderer have a cursor ("gl" has none: Mesa's loop cannot be stepped)?
bool has_cursor(const std::string& renderer);
// The renderer's loop as a cursor at its start, or nullptr when it has none. `scene` must outlive it.
std::unique_ptr<LoopCursor> make_loop_cursor(const std::string& renderer, const Scene& scene,
                                             const RenderOptions& options);

}  // namespace rastray
