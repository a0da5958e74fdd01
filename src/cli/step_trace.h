// rastray step --left-trace: a student's trace (common/step/trace_cursor.h) replayed to the position where
// rastray's naive loop of the same order stands after --outer K and --inner J, the two frames side by side,
// and where the two first part (renderers/trace_lockstep.h). docs/grading.md, "Stepping your own loop".
#pragma once
#include <cstdint>
#include <string>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::cli {

struct TraceStep {
  std::string trace;  // the student's trace.jsonl
  std::string renderer;  // ours: raster-naive or raytrace-naive
  std::string out;  // the picture (empty: none)
  uint64_t outer = 0, inner = 0;
  int zoom = 1;
  bool json = false;
};

// Checks what the command line alone can tell (throws InputError).
void check_trace_step(const TraceStep& s);
// Reads and checks the trace against the loaded scene, steps both, writes --out, prints; returns the exit status.
int run_trace_step(const TraceStep& s, const Scene& scene, const RenderOptions& options);

}  // namespace rastray::cli
