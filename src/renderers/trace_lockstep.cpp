#include "renderers/trace_lockstep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include "renderers/loop_cursors.h"

namespace rastray {

namespace {

// Our loop's tests, one at a time, as a student's trace records them: every ray test of the raycaster; the
// rasterizer's covered pixels only (its coverage test of a pixel outside is not a test the student's trace
// lists). Each inner step's events go to a fresh small record, read and dropped.
class OurTests {
 public:
  OurTests(const Scene& scene, const RenderOptions& options, const std::string& loop)
      : cursor_(make_loop_cursor(loop, scene, options)), raster_(loop == "raster-naive"), width_(scene.camera.width) {}

  std::optional<TraceTest> next() {
    while (queue_.empty() && !cursor_->done()) step();
    if (queue_.empty()) return std::nullopt;
    TraceTest t = queue_.front();
    queue_.pop_front();
    return t;
  }

 private:
  void step() {
    EventTrace events(1 << 12, EventTrace::Keep::First);  // one test's events, and a pixel's shadow tests
    cursor_->set_trace(&events);
    cursor_->advance(StepUnit::Inner);
    cursor_->set_trace(nullptr);
    for (const LoopEvent& e : events.events()) {
      const int64_t pixel = int64_t(e.y) * width_ + e.x;
      if (e.kind == EventKind::Coverage && (e.outcome || !raster_))
        queue_.push_back(
            {e.prim, e.x, e.y, false, raster_ ? int64_t(e.prim) : pixel, raster_ ? pixel : int64_t(e.prim), e.t});
      if (e.kind == EventKind::Depth && !queue_.empty() && queue_.back().prim == e.prim && queue_.back().x == e.x &&
          queue_.back().y == e.y)
        queue_.back().accepted = e.outcome;
    }
  }

  std::unique_ptr<LoopCursor> cursor_;
  bool raster_;
  int64_t width_;
  std::deque<TraceTest> queue_;
};

bool same(const TraceTest& a, const TraceTest& b) {
  return a.prim == b.prim && a.x == b.x && a.y == b.y && a.accepted == b.accepted;
}

TraceTest test_of(const TraceEvent& e) { return {e.prim, e.x, e.y, e.accepted, e.outer, e.inner, e.t}; }

std::string test_words(const TraceTest& t) {
  return "primitive " + std::to_string(t.prim) + " at pixel (" + std::to_string(t.x) + ", " + std::to_string(t.y) +
         "), " + (t.accepted ? "kept" : "not kept");
}

}  // namespace

Lockstep step_in_lockstep(const Scene& scene, const RenderOptions& options, const std::string& loop,
                          const std::vector<TraceEvent>& trace, size_t max_tests) {
  Lockstep l;
  l.loop = loop;
  l.theirs = trace.size();
  OurTests ours(scene, options, loop);
  bool parted = false;
  for (uint64_t k = 0; k < max_tests; ++k) {
    std::optional<TraceTest> o = ours.next();
    if (!o) break;
    ++l.ours;
    if (parted) continue;  // counting the rest of ours
    if (k < trace.size() && same(test_of(trace[k]), *o)) {
      ++l.matched;
      continue;
    }
    parted = true;
    l.our_test = o;
    if (k < trace.size()) l.their_test = test_of(trace[k]);
  }
  if (!parted && l.matched < trace.size()) l.their_test = test_of(trace[l.matched]);
  return l;
}

std::string trace_test_words(const TraceTest& t) {
  char tt[32];
  std::snprintf(tt, sizeof tt, "%.9g", t.t);
  return "outer " + std::to_string(t.outer) + ", inner " + std::to_string(t.inner) + ", pixel (" + std::to_string(t.x) +
         ", " + std::to_string(t.y) + "), primitive " + std::to_string(t.prim) + ", t " +
         (std::isfinite(t.t) ? tt : "none") + ", " + (t.accepted ? "kept" : "not kept");
}

std::string Lockstep::line() const {
  if (in_lockstep()) return "in lockstep: all " + std::to_string(theirs) + " tests the same as " + loop + "'s";
  std::string w = "parts at test " + std::to_string(matched + 1) + ": yours ";
  w += their_test ? trace_test_words(*their_test) : std::string("has ended");
  w += "; ours ";
  w += our_test ? trace_test_words(*our_test) : std::string("has ended");
  return w;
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

}  // namespace rastray
