#include "renderers/loop_cursors.h"

#include "raster/raster_cursors.h"
#include "raytrace/raytrace_cursors.h"

namespace rastray {

bool has_cursor(const std::string& renderer) {
  return renderer == "raster" || renderer == "raster-naive" || renderer == "raytrace" || renderer == "raytrace-naive";
}

std::unique_ptr<LoopCursor> make_loop_cursor(const std::string& renderer, const Scene& scene,
                                             const RenderOptions& options) {
  if (renderer == "raster") return raster::make_fast_cursor(scene, options);
  if (renderer == "raster-naive") return raster::make_naive_cursor(scene, options);
  if (renderer == "raytrace") return raytrace::make_fast_cursor(scene, options);
  if (renderer == "raytrace-naive") return raytrace::make_naive_cursor(scene, options);
  return nullptr;
}

}  // namespace rastray
