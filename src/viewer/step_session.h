// Both loops as stepping cursors (common/step/loop_cursor.h) on one scene: step inner, step outer, step a block,
// run to the end, play at a speed, and lockstep by work (the right loop is advanced until it has done as
// many tests as the left: the two loop orders compared at equal cost). Runs on the UI thread within a
// time budget per frame, so the window stays responsive however fast it plays. With a student's trace
// (--left-trace), the left is its replay (common/step/trace_cursor.h) and the right, rastray's naive loop of
// the same order, follows it by position: both stand after the same test, whatever the lockstep setting.
#pragma once
#include <array>
#include <memory>
#include <string>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/loop_cursor.h"
#include "common/step/student_trace.h"
#include "common/step/trace_cursor.h"

namespace rastray::viewer {

struct PlaySettings {
  StepUnit unit = StepUnit::Outer;  // what one step of play is
  double steps_per_second = 20;
  bool lockstep = false;
  bool arrows_walk_lesson = false;  // a lesson's steps take the right arrow (step outer stays on its button)
};

class StepSession {
 public:
  // A side whose renderer has no cursor stays empty (cursor(side) == nullptr).
  // `left_trace`: a student's trace for the left side, replayed beside the right (a naive loop).
  StepSession(std::shared_ptr<const Scene> scene, const std::string& left, const std::string& right,
              const std::array<RenderOptions, 2>& options,
              std::shared_ptr<const std::vector<TraceEvent>> left_trace = nullptr);

  LoopCursor* cursor(int side) const { return cursors_[side].get(); }
  const std::string& renderer(int side) const { return renderers_[side]; }
  const std::shared_ptr<const Scene>& scene() const { return scene_; }
  // With a student's trace: where it first parts from the right's loop, in a line (renderers/trace_lockstep.h).
  const std::string& parting() const { return parting_; }

  // `count` steps of `unit` for both loops (in lockstep: the left steps, the right follows by work).
  void step(StepUnit unit, uint64_t count, const PlaySettings& play);
  void play(bool on) {
    playing_ = on;
    carry_ = 0;
  }
  bool playing() const { return playing_; }
  void run_to_end() {
    running_to_end_ = true;
    playing_ = false;
  }
  bool running_to_end() const { return running_to_end_; }
  // Advances by the time since the last frame, spending at most `budget_s` of it.
  void tick(double dt_s, const PlaySettings& play, double budget_s = 0.015);
  bool done() const;
  // Did a frame change since the last call?
  bool take_changed();

 private:
  void step_both(StepUnit unit, const PlaySettings& play);

  std::shared_ptr<const Scene> scene_;
  std::array<std::string, 2> renderers_;
  std::array<std::unique_ptr<LoopCursor>, 2> cursors_;
  TraceCursor* trace_ = nullptr;  // cursors_[0] when it replays a student's trace
  std::string parting_;
  bool playing_ = false, running_to_end_ = false, changed_ = true;
  double carry_ = 0;  // fractional steps owed by play
};

const char* step_unit_name(StepUnit unit);
const char* phase_name(CursorPhase phase);

}  // namespace rastray::viewer
