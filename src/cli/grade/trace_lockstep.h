// A student's trace (trace.jsonl) stepped in lockstep with rastray's naive loop of the same order: the
// rasterizer (for each triangle, for each covered pixel: the depth test) or the raycaster (for each pixel, for
// each primitive: the ray test and whether it became the closest). Test k of the student's loop is set beside
// test k of ours; the first one where the primitive, the pixel or the decision differ is where the student's
// loop order, coverage (the inside test, culling, clipping) or closest-hit selection parts from ours.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/grade/hypotheses.h"
#include "cli/grade/student_outputs.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::cli::grade {

// One test as both traces record it.
struct TraceTest {
  uint32_t prim = 0;
  int x = 0, y = 0;
  bool accepted = false;
};

struct Lockstep {
  std::string loop;  // "raster-naive" or "raytrace-naive": the loop the trace is set beside
  uint64_t theirs = 0, ours = 0;  // tests in each trace
  uint64_t matched = 0;  // tests equal from the start, before the first that differs
  std::optional<TraceTest> their_test, our_test;  // at the first difference (nothing: that trace had ended)
  bool in_lockstep() const { return matched == theirs && theirs == ours; }
  std::string words() const;  // a paragraph for the report
};

// Steps `trace` beside rastray's loop for `loop` (Any: raster when every event's outer index is its primitive,
// as a rasterizer's are). At most `max_tests` of ours are recorded (the comparison stops there).
Lockstep step_in_lockstep(const Scene& scene, const RenderOptions& options, LoopKind loop,
                          const std::vector<TraceEvent>& trace, size_t max_tests = 10000000);

}  // namespace rastray::cli::grade
