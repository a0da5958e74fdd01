#include "viewer/step_session.h"

#include <chrono>
#include <cmath>
#include <utility>

#include "common/util/errors.h"
#include "renderers/loop_cursors.h"
#include "renderers/trace_lockstep.h"

namespace rastray::viewer {

const char* step_unit_name(StepUnit unit) {
  switch (unit) {
    case StepUnit::Inner:
      return "inner";
    case StepUnit::Outer:
      return "outer";
    case StepUnit::Block:
      return "block";
    case StepUnit::End:
      return "end";
  }
  return "?";
}

const char* phase_name(CursorPhase phase) {
  switch (phase) {
    case CursorPhase::Loop:
      return "loop";
    case CursorPhase::Finish:
      return "finish (shadows and shading)";
    case CursorPhase::Done:
      return "done";
  }
  return "?";
}

StepSession::StepSession(std::shared_ptr<const Scene> scene, const std::string& left, const std::string& right,
                         const std::array<RenderOptions, 2>& options,
                         std::shared_ptr<const std::vector<TraceEvent>> left_trace)
    : scene_(std::move(scene)), renderers_{left, right} {
  for (int side = 0; side < 2; ++side)
    cursors_[side] = make_loop_cursor(renderers_[side], *scene_, options[size_t(side)]);
  if (left_trace) {
    renderers_[0] = "your trace";
    try {  // another scene or frame size chosen in the viewer: the trace no longer fits it
      check_trace_fits(*left_trace, "your trace", scene_->camera.width, scene_->camera.height,
                       uint32_t(scene_->primitive_count()));
    } catch (const InputError& e) {
      cursors_[0].reset();
      parting_ = std::string("cannot be stepped on this scene: ") + e.what();
      return;
    }
    auto trace = std::make_unique<TraceCursor>(*scene_, *left_trace, right == "raster-naive");
    trace_ = trace.get();
    cursors_[0] = std::move(trace);
    parting_ = step_in_lockstep(*scene_, options[1], right, *left_trace).line();
  }
}

bool StepSession::done() const {
  for (const auto& c : cursors_)
    if (c && !c->done()) return false;
  return true;
}

bool StepSession::take_changed() { return std::exchange(changed_, false); }

void StepSession::step_both(StepUnit unit, const PlaySettings& play) {
  LoopCursor* left = cursors_[0].get();
  LoopCursor* right = cursors_[1].get();
  if (trace_ && right) {
    // The trace leads, ours follows to the same test; once the trace is done, ours goes on alone.
    if (!trace_->done()) {
      trace_->advance(unit);
      follow_trace(*right, *trace_);
    } else {
      right->advance(unit);
    }
  } else if (play.lockstep && left && right) {
    // The left loop leads; the right does as many tests. Once the left is done, the right goes on alone.
    if (!left->done()) {
      left->advance(unit);
      right->advance_to_work(left->work());
    } else {
      right->advance(unit);
    }
  } else {
    if (left) left->advance(unit);
    if (right) right->advance(unit);
  }
  changed_ = true;
}

void StepSession::step(StepUnit unit, uint64_t count, const PlaySettings& play) {
  for (uint64_t i = 0; i < count && !done(); ++i) step_both(unit, play);
}

void StepSession::tick(double dt_s, const PlaySettings& play, double budget_s) {
  using Clock = std::chrono::steady_clock;
  if (done()) {
    playing_ = running_to_end_ = false;
    return;
  }
  auto start = Clock::now();
  auto over_budget = [&] { return std::chrono::duration<double>(Clock::now() - start).count() > budget_s; };
  if (running_to_end_) {
    // Blocks (a row, a tile, a primitive's pass) until the budget is spent; the rest next frame.
    while (!done() && !over_budget()) step_both(StepUnit::Block, play);
    if (done()) running_to_end_ = false;
    return;
  }
  if (!playing_) return;
  carry_ += dt_s * play.steps_per_second;
  double owed = std::floor(carry_);
  carry_ -= owed;
  for (double n = 0; n < owed && !done(); ++n) {
    step_both(play.unit, play);
    if (over_budget()) {
      carry_ = 0;  // as fast as this machine goes: drop what cannot be done in time
      break;
    }
  }
}

}  // namespace rastray::viewer
