// A loop run as a resumable cursor: the loop body render() runs, advanced a step at a time, its state
// readable between steps. Running a cursor to the end gives, bit for bit, the frame render() gives.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/step/loop_events.h"

namespace rastray {

// How far one step goes.
enum class StepUnit {
  Inner,  // a pixel of the current triangle (raster) / a primitive or a BVH node for the current pixel (raytrace)
  Outer,  // a triangle (raster) / a pixel (raytrace); a begun one is finished
  Block,  // a row of pixels (raytrace; the naive rasterizer's pass over the screen) / a tile (fast rasterizer)
  End,  // to the end
};

enum class CursorPhase {
  Loop,  // the loop: visibility (raster), or visibility, shadows and shading pixel by pixel (raytrace)
  Finish,  // raster only: the loop is over; shadows and shading of the whole frame remain, done in one step
  Done,
};

// The outcome of the last test the loop performed.
struct LastTest {
  bool performed = false;  // false before the first test
  bool covered = false;  // raster: pixel centre inside; raytrace: the ray hits the primitive in range
  std::optional<bool> depth_passed;  // when covered: closer than what the pixel held
  std::optional<bool> node_entered;  // when the test was a BVH node's box (the fast raycaster)
  double t = std::numeric_limits<double>::quiet_NaN();  // ray parameter of the hit (ray-testing loops)
  double depth = std::numeric_limits<double>::quiet_NaN();  // eye-space depth of the tested point, when known
};

// A line on the screen, in pixel coordinates (x right, y down; pixel centres at +0.5).
struct ScreenSegment {
  glm::dvec2 a, b;
};

// Where the loop is.
struct CursorPosition {
  CursorPhase phase = CursorPhase::Loop;
  uint64_t outer = 0;  // outer iterations finished
  uint64_t outer_total = 0;  // all of them: triangles (raster) or pixels (raytrace)
  uint64_t inner = 0;  // inner iterations done in the outer iteration under way (0 between two)
  uint64_t inner_total = 0;  // how many it has (0 when not known ahead: the BVH walk)
  uint32_t prim = kNoPrim;  // the primitive of the current or last test
  int64_t triangle = -1;  // the fast rasterizer's triangle index (a tessellated sphere is many)
  int64_t node = -1;  // the fast raycaster's BVH node of the last test
  int x = -1, y = -1;  // the current pixel: the last tested (raster) or the one being traced (raytrace)
  int box_x0 = 0, box_y0 = 0, box_x1 = -1, box_y1 = -1;  // raster: the pixels the current triangle tests
  std::vector<ScreenSegment> outline;  // the current triangle, sphere or BVH node box, as seen on screen
};

// The work a loop has done: the tests it performed (coverage or ray-primitive tests, and BVH box tests).
inline uint64_t work_of(const Counters& k) { return k.intersection_tests + k.bvh_nodes_visited; }

class LoopCursor {
 public:
  virtual ~LoopCursor() = default;

  // Advances `count` steps of `unit`; in the Finish phase any step runs the finish. False once done.
  bool advance(StepUnit unit, uint64_t count = 1) {
    for (uint64_t n = 0; n < count && !done(); ++n) {
      if (unit == StepUnit::End) {
        run_to_end();
        break;
      }
      if (phase() == CursorPhase::Finish)
        finish();
      else if (unit == StepUnit::Inner)
        step_inner();
      else if (unit == StepUnit::Outer)
        step_outer();
      else
        step_block();
    }
    return !done();
  }
  // Inner steps until work() reaches `target` (or the end): two loops in lockstep at the same cost.
  bool advance_to_work(uint64_t target) {
    while (!done() && work() < target) advance(StepUnit::Inner);
    return !done();
  }
  bool done() const { return phase() == CursorPhase::Done; }
  uint64_t work() const { return work_of(frame().counters); }

  virtual std::string loop() const = 0;  // "raster", "raster-naive", "raytrace", "raytrace-naive"
  virtual const FrameBuffer& frame() const = 0;  // the frame so far, with the counters so far
  virtual CursorPosition position() const = 0;
  virtual const LastTest& last_test() const = 0;

  // Events go to `trace` from now on (nullptr: none). The cursor does not own it.
  void set_trace(EventTrace* trace) { trace_ = trace; }

 protected:
  virtual CursorPhase phase() const = 0;
  virtual void step_inner() = 0;  // called in the Loop phase only
  virtual void step_outer() = 0;
  virtual void step_block() = 0;
  virtual void finish() = 0;  // called in the Finish phase only
  virtual void run_to_end() = 0;
  bool tracing() const { return trace_ != nullptr; }
  void record(LoopEvent e) const {
    if (!trace_) return;
    e.work = work();
    trace_->record(e);
  }

 private:
  EventTrace* trace_ = nullptr;
};

}  // namespace rastray
