#include "renderers/loop_cursors.h"

#include "renderers/registry.h"

namespace rastray {

bool has_cursor(const std::string& renderer) {
  const RendererEntry* e = find_renderer(renderer);
  return e && e->make_cursor;
}

std::unique_ptr<LoopCursor> make_loop_cursor(const std::string& renderer, const Scene& scene,
                                             const RenderOptions& options) {
  const RendererEntry* e = find_renderer(renderer);
  return e && e->make_cursor ? e->make_cursor(scene, options) : nullptr;
}

}  // namespace rastray
