#include "cli/grade/trace_lockstep.h"

#include <algorithm>

#include "renderers/loop_cursors.h"

namespace rastray::cli::grade {

namespace {

bool looks_like_raster(const std::vector<TraceEvent>& trace) {
  return std::all_of(trace.begin(), trace.end(), [](const TraceEvent& e) { return e.outer == int64_t(e.prim); });
}

// Our loop's tests, as a student's trace records them: every ray test of the raycaster; the rasterizer's
// covered pixels only (its coverage test of a pixel outside is not a test the student's trace lists).
std::vector<TraceTest> our_tests(const EventTrace& events, bool raster) {
  std::vector<TraceTest> tests;
  for (const LoopEvent& e : events.events()) {
    if (e.kind == EventKind::Coverage && (e.outcome || !raster)) tests.push_back({e.prim, e.x, e.y, false});
    if (e.kind == EventKind::Depth && !tests.empty() && tests.back().prim == e.prim && tests.back().x == e.x &&
        tests.back().y == e.y)
      tests.back().accepted = e.outcome;
  }
  return tests;
}

bool same(const TraceTest& a, const TraceTest& b) {
  return a.prim == b.prim && a.x == b.x && a.y == b.y && a.accepted == b.accepted;
}

std::string test_words(const TraceTest& t) {
  return "primitive " + std::to_string(t.prim) + " at pixel (" + std::to_string(t.x) + ", " + std::to_string(t.y) +
         "), " + (t.accepted ? "kept" : "not kept");
}

}  // namespace

Lockstep step_in_lockstep(const Scene& scene, const RenderOptions& options, LoopKind loop,
                          const std::vector<TraceEvent>& trace, size_t max_tests) {
  const bool raster = loop == LoopKind::Raster || (loop == LoopKind::Any && looks_like_raster(trace));
  Lockstep l;
  l.loop = raster ? "raster-naive" : "raytrace-naive";
  // Each test is a coverage event and, when covered, a depth and a write event; the shadow tests come on top.
  EventTrace events(std::min<size_t>(4 * max_tests, 40000000), EventTrace::Keep::First);
  std::unique_ptr<LoopCursor> cursor = make_loop_cursor(l.loop, scene, options);
  cursor->set_trace(&events);
  cursor->advance(StepUnit::End);
  std::vector<TraceTest> ours = our_tests(events, raster);
  if (ours.size() > max_tests) ours.resize(max_tests);
  l.theirs = trace.size();
  l.ours = ours.size();
  const size_t n = std::min(trace.size(), ours.size());
  size_t k = 0;
  for (; k < n; ++k) {
    const TraceTest theirs{trace[k].prim, trace[k].x, trace[k].y, trace[k].accepted};
    if (!same(theirs, ours[k])) break;
  }
  l.matched = k;
  if (k < trace.size()) l.their_test = TraceTest{trace[k].prim, trace[k].x, trace[k].y, trace[k].accepted};
  if (k < ours.size()) l.our_test = ours[k];
  return l;
}

std::string Lockstep::words() const {
  std::string w = "Your trace (" + std::to_string(theirs) + " tests) beside rastray's " + loop + " loop (" +
                  std::to_string(ours) + " tests): ";
  if (in_lockstep()) return w + "every test is the same, in the same order, with the same decision.\n";
  w += "the first " + std::to_string(matched) + " tests are the same; test " + std::to_string(matched + 1) + " is ";
  if (!their_test) return w + "not in your trace (it ends there), ours is " + test_words(*our_test) + ".\n";
  if (!our_test) return w + test_words(*their_test) + " in yours, after our loop has ended.\n";
  w += test_words(*their_test) + " in yours and " + test_words(*our_test) + " in ours: ";
  if (their_test->prim == our_test->prim && their_test->x == our_test->x && their_test->y == our_test->y)
    return w + "the same test, another decision (the depth test or the closest-hit selection parts here).\n";
  return w +
         "another test (the loop order, or which pixels and primitives are tested: the inside test, culling, "
         "clipping, parts here).\n";
}

}  // namespace rastray::cli::grade
