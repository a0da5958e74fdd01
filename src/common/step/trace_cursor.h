// A student's trace (common/step/student_trace.h) replayed as a loop cursor, event by event, so `rastray step`
// and the viewer step it beside rastray's naive loop of the same order. The replay knows only what the trace
// says: which primitive was tested at which pixel and whether it became the pixel's closest hit. So its frame
// holds, where a test was accepted, the primitive's id, a flat colour per primitive and the t written (as eye
// depth: the kits' rasterizers write eye depth; a raycaster's t is turned into eye depth along its ray).
// Positions are the trace's own indices: after test (outer o, inner i) the cursor is at outer o, inner i + 1
// (at outer o + 1, inner 0 when the next test is of another outer iteration),
// which is where rastray's naive loops are after the same test (raster-naive: o a primitive, i a pixel;
// raytrace-naive: o a pixel, i a primitive). follow_trace() steps our loop up to that position.
#pragma once
#include <filesystem>
#include <memory>
#include <vector>

#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/step/loop_cursor.h"
#include "common/step/student_trace.h"

namespace rastray {

class TraceCursor final : public LoopCursor {
 public:
  // `raster`: the trace is a rasterizer's (outer: primitive, inner: pixel), else a raycaster's. `scene` must
  // outlive the cursor.
  TraceCursor(const Scene& scene, std::vector<TraceEvent> trace, bool raster);

  std::string loop() const override { return raster_ ? "your trace (raster)" : "your trace (raytrace)"; }
  const FrameBuffer& frame() const override { return frame_; }
  const LastTest& last_test() const override { return last_; }
  CursorPosition position() const override;
  uint64_t replayed() const { return next_; }  // events replayed so far
  // Replays the events before position (outer, inner), in the trace's order: those a naive loop of the same
  // order has done when it stands there. Stops at the first event that is not before it.
  void replay_before(uint64_t outer, uint64_t inner);
  const std::vector<TraceEvent>& trace() const { return trace_; }

 protected:
  CursorPhase phase() const override { return next_ < trace_.size() ? CursorPhase::Loop : CursorPhase::Done; }
  void step_inner() override { replay_one(); }
  void step_outer() override;
  void step_block() override;
  void finish() override {}
  void run_to_end() override {
    while (next_ < trace_.size()) replay_one();
  }

 private:
  void replay_one();
  // Replays events while the next one is in the same group as the last replayed (same outer; and same row).
  void replay_while_same(bool row_too);

  const Scene& scene_;
  CameraFrame cam_;
  std::vector<TraceEvent> trace_;
  bool raster_;
  FrameBuffer frame_;
  size_t next_ = 0;  // the next event to replay
  LastTest last_;
};

// Is the trace a rasterizer's? Every event's outer index is its primitive, as a rasterizer's trace has it.
bool looks_like_raster_trace(const std::vector<TraceEvent>& trace);

// Inner steps of `ours` (a naive loop of the same order) until it stands where `theirs` stands, or past it,
// or at its end: the two side by side after the same test. A trace whose positions go backwards (another
// loop order) leaves ours where it is.
void follow_trace(LoopCursor& ours, const TraceCursor& theirs);

}  // namespace rastray
