#include "common/step/trace_cursor.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/step/cursor_outline.h"

namespace rastray {

namespace {

// A flat colour per primitive id, hues a golden angle apart so that neighbouring ids differ (linear RGB).
glm::vec3 flat_colour(uint32_t prim) {
  const double hue = std::fmod(prim * 0.618033988749895, 1.0) * 6.0;
  const double f = hue - std::floor(hue);
  const double v = 0.85, s = 0.6, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  const double* c = rgb[int(hue) % 6];
  return glm::vec3(float(c[0] * c[0]), float(c[1] * c[1]), float(c[2] * c[2]));  // roughly sRGB to linear
}

bool before(uint64_t o1, uint64_t i1, uint64_t o2, uint64_t i2) { return o1 < o2 || (o1 == o2 && i1 < i2); }

}  // namespace

TraceCursor::TraceCursor(const Scene& scene, std::vector<TraceEvent> trace, bool raster)
    : scene_(scene),
      cam_(scene.camera),
      trace_(std::move(trace)),
      raster_(raster),
      frame_(scene.camera.width, scene.camera.height, scene.background) {}

CursorPosition TraceCursor::position() const {
  CursorPosition p;
  p.phase = phase();
  const uint64_t pixels = uint64_t(frame_.width) * frame_.height, prims = scene_.primitive_count();
  p.outer_total = raster_ ? prims : pixels;
  p.inner_total = raster_ ? pixels : prims;
  if (next_ == 0) return p;
  const TraceEvent& e = trace_[next_ - 1];
  p.outer = uint64_t(std::max<int64_t>(e.outer, 0));
  p.inner = uint64_t(std::max<int64_t>(e.inner, 0)) + 1;
  // The last test of its outer iteration (the next is another's): that iteration is finished, as a naive
  // loop's is between two (outer + 1, inner 0).
  if (next_ == trace_.size() || trace_[next_].outer != e.outer) {
    p.outer += 1;
    p.inner = 0;
  }
  p.prim = e.prim;
  p.x = e.x;
  p.y = e.y;
  if (phase() == CursorPhase::Loop && e.prim < prims) outline_primitive(scene_, cam_, e.prim, p.outline);
  return p;
}

void TraceCursor::replay_one() {
  const TraceEvent& e = trace_[next_++];
  ++frame_.counters.intersection_tests;
  const double t = raster_ ? e.t : e.t * glm::dot(cam_.pixel_direction(e.x, e.y), cam_.forward);
  last_ = LastTest{};
  last_.performed = true;
  // A raycaster's miss is written with no t (or a negative one); a rasterizer lists covered pixels only.
  last_.covered = raster_ || (std::isfinite(e.t) && e.t >= 0);
  if (last_.covered) {
    last_.depth_passed = e.accepted;
    last_.t = e.t;
    last_.depth = t;
  }
  (e.accepted ? frame_.counters.depth_tests_passed : frame_.counters.depth_tests_failed) += last_.covered;
  if (!e.accepted || e.x < 0 || e.y < 0 || e.x >= frame_.width || e.y >= frame_.height) return;  // checked before
  const size_t i = frame_.index(e.x, e.y);
  frame_.prim[i] = e.prim;
  frame_.color[i] = flat_colour(e.prim);
  frame_.depth[i] = std::isfinite(t) ? float(t) : kNoDepth;
}

void TraceCursor::replay_while_same(bool row_too) {
  if (next_ == trace_.size()) return;
  if (next_ == 0) replay_one();
  const TraceEvent& last = trace_[next_ - 1];
  const int64_t outer = last.outer;
  const int y = last.y;
  while (next_ < trace_.size()) {
    const TraceEvent& e = trace_[next_];
    // A raycaster's row is its pixels' y; a rasterizer's is a row of the current primitive's pixels.
    const bool same = row_too ? (e.y == y && (!raster_ || e.outer == outer)) : e.outer == outer;
    if (!same) break;
    replay_one();
  }
}

void TraceCursor::step_outer() {
  const bool at_boundary = next_ == 0 || next_ == trace_.size() || trace_[next_].outer != trace_[next_ - 1].outer;
  if (at_boundary && next_ < trace_.size()) replay_one();  // the next outer iteration, whole
  replay_while_same(false);
}

void TraceCursor::step_block() {
  const bool at_boundary = next_ == 0 || next_ == trace_.size() || trace_[next_].y != trace_[next_ - 1].y ||
                           (raster_ && trace_[next_].outer != trace_[next_ - 1].outer);
  if (at_boundary && next_ < trace_.size()) replay_one();
  replay_while_same(true);
}

void TraceCursor::replay_before(uint64_t outer, uint64_t inner) {
  while (next_ < trace_.size()) {
    const TraceEvent& e = trace_[next_];
    if (e.outer >= 0 && e.inner >= 0 && !before(uint64_t(e.outer), uint64_t(e.inner), outer, inner)) break;
    replay_one();
  }
}

bool looks_like_raster_trace(const std::vector<TraceEvent>& trace) {
  return std::all_of(trace.begin(), trace.end(), [](const TraceEvent& e) { return e.outer == int64_t(e.prim); });
}

void follow_trace(LoopCursor& ours, const TraceCursor& theirs) {
  if (theirs.replayed() == 0) return;
  const CursorPosition target = theirs.position();
  while (!ours.done()) {
    const CursorPosition p = ours.position();
    if (p.phase != CursorPhase::Loop || !before(p.outer, p.inner, target.outer, target.inner)) break;
    ours.advance(StepUnit::Inner);
  }
}

}  // namespace rastray
