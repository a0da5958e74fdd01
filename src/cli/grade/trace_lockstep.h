// grade's view of the lockstep (renderers/trace_lockstep.h): the loop chosen by --loop, or, with `any`, by
// the trace itself (a trace whose every outer index is its primitive is a rasterizer's).
#pragma once
#include <vector>

#include "cli/grade/hypotheses.h"
#include "cli/grade/student_outputs.h"
#include "renderers/trace_lockstep.h"

namespace rastray::cli::grade {

using rastray::Lockstep;
using rastray::TraceTest;

Lockstep step_in_lockstep(const Scene& scene, const RenderOptions& options, LoopKind loop,
                          const std::vector<TraceEvent>& trace, size_t max_tests = 10000000);

}  // namespace rastray::cli::grade
