// The stepping toolbar and the live state of both cursors: where each loop is (outer and inner iteration,
// the primitive and pixel) and its counters so far.
#pragma once
#include "common/scene/scene.h"
#include "viewer/step_session.h"

struct ImFont;

namespace rastray::viewer {

struct StepControlsOutcome {
  bool leave = false;  // back to full renders
  bool restart = false;  // new cursors at the start
};

StepControlsOutcome draw_step_controls(StepSession& session, PlaySettings& play);
// One side's cursor state, as a few lines (the label names the side and the loop).
// `scene`: the stepped scene, so the rasterizer's triangle count can say how many are the scene's own and how
// many its spheres' and shapes' tessellations added.
void draw_cursor_state(const char* label, const LoopCursor* cursor, ImFont* mono, const Scene* scene = nullptr);

}  // namespace rastray::viewer
