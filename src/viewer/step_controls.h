// The stepping toolbar and the live state of both cursors: where each loop is (outer and inner iteration,
// the primitive and pixel) and its counters so far.
#pragma once
#include "viewer/step_session.h"

struct ImFont;

namespace rastray::viewer {

struct StepControlsOutcome {
  bool leave = false;  // back to full renders
  bool restart = false;  // new cursors at the start
};

StepControlsOutcome draw_step_controls(StepSession& session, PlaySettings& play);
// One side's cursor state, as a few lines (the label names the side and the loop).
void draw_cursor_state(const char* label, const LoopCursor* cursor, ImFont* mono);

}  // namespace rastray::viewer
