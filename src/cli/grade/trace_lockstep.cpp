#include "cli/grade/trace_lockstep.h"

#include "common/step/trace_cursor.h"

namespace rastray::cli::grade {

Lockstep step_in_lockstep(const Scene& scene, const RenderOptions& options, LoopKind loop,
                          const std::vector<TraceEvent>& trace, size_t max_tests) {
  const bool raster = loop == LoopKind::Raster || (loop == LoopKind::Any && looks_like_raster_trace(trace));
  return rastray::step_in_lockstep(scene, options, raster ? "raster-naive" : "raytrace-naive", trace, max_tests);
}

}  // namespace rastray::cli::grade
