// The stepping toolbar and its keys. (Where each loop is and its counters so far are facts: cursor_facts.)
#pragma once
#include "viewer/step_session.h"

namespace rastray::viewer {

struct StepControlsOutcome {
  bool leave = false;  // back to full renders
  bool restart = false;  // new cursors at the start
};

// The stepping toolbar (play, step inner / outer / block, run to the end, restart, leave, speed, lockstep).
StepControlsOutcome draw_step_controls(StepSession& session, PlaySettings& play);
// The keys, for the lecture: space plays and pauses, right arrow steps outer, down arrow inner, End runs on.
void handle_step_keys(StepSession& session, const PlaySettings& play);

}  // namespace rastray::viewer
