// The figures under each panel, as facts (facts.h): a loop's counters, its cost, its stepping cursor and its
// probe; the diff's counts, the referee's verdicts and the colour keys. Each panel also has one call-out:
// its headline figure, drawn in large type in the projector layout. The numbers come from the frames
// themselves, never from the layout, so they are the same in every layout and window.
#pragma once
#include <string>

#include "common/shading/render_options.h"
#include "common/step/loop_cursor.h"
#include "viewer/colour_bar.h"
#include "viewer/diff_panel.h"
#include "viewer/facts.h"
#include "viewer/probe.h"
#include "viewer/structure_view.h"

namespace rastray::viewer {

// What a loop panel shows, for its facts.
struct LoopFactsInput {
  int side = 0;  // 0 left, 1 right: the keys' prefix
  std::string renderer;
  const FrameBuffer* frame = nullptr;
  RenderOptions options;  // what the frame was rendered with
  bool complete = false;
  double time_s = 0, mean_time_s = 0;
  int renders = 0;
  bool cost_view = false;  // the panel shows its cost
  uint32_t cost_scale = 0;  // the cost view's scale, shared by both panels (as compare's cost images)
  double cost_mean = 0;  // of this frame's total cost per pixel
  uint32_t cost_max = 0;
};

// "left." or "right.".
std::string side_prefix(int side);
// The loop's counters (with the words its loop order gives them), where its time went, its cost.
FactList loop_facts(const LoopFactsInput& in);
// Its headline: the work it did ("125 275 184 tests"), or in a cost view the mean and largest cost per pixel.
Fact loop_callout(const LoopFactsInput& in);

// A stepping cursor: where the loop is, its last test, its counters so far. `scene`: the stepped scene
// (for the rasterizer's triangle count: the scene's own and its tessellations').
FactList cursor_facts(int side, const LoopCursor* cursor, const Scene* scene);
// Its headline: "9 000 / 19 200 pixels".
Fact cursor_callout(int side, const LoopCursor* cursor);

// The probe at one pixel, in short: what the frame holds, what the loop tested, each light's shadow test.
// `pinned`: the probe is pinned (a lesson's point), so its lines come before the counters.
FactList probe_facts(int side, const PixelProbe& probe, const Scene* scene, bool pinned);

// The diff panel: its key, the mismatch counts, the referee's verdicts (all of them, and by kind of
// disagreement), the shadow counts. `drawn`: while stepping, how many pixels both loops have drawn (the
// counts are of those); -1 when not stepping.
struct DiffFactsInput {
  const DiffPanel* diff = nullptr;
  DiffSettings settings;
  ColourBarLabels names;
  int64_t drawn = -1;
};
FactList diff_facts(const DiffFactsInput& in);
// Its headline: "17 px differ", "shadow on the left only: 4 849 px", ...
Fact diff_callout(const DiffFactsInput& in);

}  // namespace rastray::viewer
