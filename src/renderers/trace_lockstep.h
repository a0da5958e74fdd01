// A student's trace (common/step/student_trace.h) set beside rastray's naive loop of the same order, test for
// test: the rasterizer (for each primitive, each covered pixel: the depth test) or the raycaster (for each
// pixel, each primitive: the ray test and whether it became the closest). Test k of the student's loop is set
// beside test k of ours; the first where the primitive, the pixel or the decision differ is where the
// student's loop order, coverage (the inside test, culling, clipping) or closest-hit selection parts from
// ours. `rastray grade`, `rastray step --left-trace` and the viewer all use this one comparison.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/student_trace.h"

namespace rastray {

// One test as both traces record it. outer, inner and t are shown, not compared: t is each loop's own
// (rastray's loops keep the ray parameter; the kits' rasterizers write eye depth there).
struct TraceTest {
  uint32_t prim = 0;
  int x = 0, y = 0;
  bool accepted = false;
  int64_t outer = 0, inner = 0;
  double t = 0;
};

struct Lockstep {
  std::string loop;  // "raster-naive" or "raytrace-naive": the loop the trace is set beside
  uint64_t theirs = 0, ours = 0;  // tests in each trace
  uint64_t matched = 0;  // tests equal from the start, before the first that differs
  std::optional<TraceTest> their_test, our_test;  // at the first difference (nothing: that trace had ended)
  bool in_lockstep() const { return matched == theirs && theirs == ours; }
  std::string words() const;  // a paragraph for the report
  std::string line() const;  // the first parting in one line: "parts at test 36168: yours ..., ours ..."
};

// Steps `trace` beside rastray's `loop` ("raster-naive" or "raytrace-naive"). At most `max_tests` of ours
// are counted (the comparison stops there). Our loop's events are looked at one test at a time, never kept.
Lockstep step_in_lockstep(const Scene& scene, const RenderOptions& options, const std::string& loop,
                          const std::vector<TraceEvent>& trace, size_t max_tests = 10000000);

// One line for a test: "outer 3, inner 5, pixel (5, 0), primitive 3, t 2.5, kept".
std::string trace_test_words(const TraceTest& t);

}  // namespace rastray
