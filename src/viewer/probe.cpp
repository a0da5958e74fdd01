#include "viewer/probe.h"

#include <algorithm>

#include "renderers/registry.h"

namespace rastray::viewer {

PixelProbe Prober::probe(const std::string& renderer, const std::shared_ptr<const Scene>& scene,
                         const RenderOptions& options, const FrameBuffer& frame, int x, int y) {
  PixelProbe p;
  p.x = x;
  p.y = y;
  p.renderer = renderer;
  if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return p;
  size_t i = frame.index(x, y);
  p.depth = frame.depth[i];
  p.prim = frame.prim[i];
  p.color = frame.color[i];
  for (int k = 0; k < kCostKinds; ++k)
    if (frame.cost.per_pixel[k].size() == frame.color.size()) p.cost[k] = frame.cost.per_pixel[k][i];
  if (!scene || scene->camera.width != frame.width || scene->camera.height != frame.height) {
    p.note = "the frame is from another scene or size";
    return p;
  }
  const RendererEntry* entry = find_renderer(renderer);
  if (renderer == "your trace") {
    p.note = "values read from your trace's replay";
    return p;
  }
  if (!entry || !entry->make_explainer) {
    p.note = "values read from the frame (this loop runs inside Mesa)";
    return p;
  }
  auto cached = std::find_if(cache_.begin(), cache_.end(), [&](const Cached& c) { return c.renderer == renderer; });
  if (cached == cache_.end()) cached = cache_.insert(cache_.end(), Cached{renderer, nullptr, {}, nullptr});
  if (!cached->explainer || cached->scene != scene || !(cached->options == options)) {
    cached->explainer = entry->make_explainer(scene, options);
    cached->scene = scene;
    cached->options = options;
  }
  PixelExplanation e = cached->explainer->explain(p.prim, x, y);
  if (renderer == "raytrace" && options.accel != AccelStructure::Bvh)
    p.note = "tests recomputed through the BVH; the cost line is the " +
             std::string(name_of(options.accel, kAccelNames)) + " render's own";
  p.edges = e.edges;
  p.ray = e.ray;
  p.shadows = e.shadows;
  return p;
}

}  // namespace rastray::viewer
