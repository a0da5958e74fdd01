#include "cli/step_trace.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/input_identity.h"
#include "common/image/compose.h"
#include "common/image/image_io.h"
#include "common/step/cursor_overlay.h"
#include "common/step/trace_cursor.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "renderers/loop_cursors.h"
#include "renderers/trace_lockstep.h"

namespace rastray::cli {

namespace {

nlohmann::ordered_json test_json(const std::optional<TraceTest>& t) {
  if (!t) return nullptr;
  return {{"outer", t->outer},
          {"inner", t->inner},
          {"x", t->x},
          {"y", t->y},
          {"prim", t->prim},
          {"t", std::isfinite(t->t) ? nlohmann::ordered_json(t->t) : nullptr},
          {"accepted", t->accepted}};
}

nlohmann::ordered_json side_json(const LoopCursor& c) {
  const CursorPosition p = c.position();
  return {{"loop", c.loop()}, {"outer", p.outer},  {"outer_total", p.outer_total},
          {"inner", p.inner}, {"tests", c.work()}, {"covered", c.frame().covered_count()}};
}

// The caption fits its panel below 400 rows (side_by_side's font scale 1 there), as step's own pictures.
std::string caption(const LoopCursor& c, int zoom) {
  const int height = c.frame().height * zoom;
  return cursor_caption(c, height < 400 ? c.frame().width * zoom - 8 : 0);
}

}  // namespace

void check_trace_step(const TraceStep& s) {
  if (s.renderer != "raster-naive" && s.renderer != "raytrace-naive")
    throw InputError(
        "--left-trace: --renderer must be raster-naive or raytrace-naive (the loop your trace is set "
        "beside), not '" +
        s.renderer + "'");
  if (s.out.empty() && !s.json) throw InputError("--left-trace: nothing to write: give --out or --json");
  if (same_file(s.trace, s.out))
    throw InputError("--out " + s.out + ": is the input " + s.trace + " (it would be overwritten)");
}

int run_trace_step(const TraceStep& s, const Scene& scene, const RenderOptions& options) {
  std::vector<TraceEvent> events = read_trace(s.trace);
  const uint32_t prims = uint32_t(scene.primitive_count());
  check_trace_fits(events, s.trace, scene.camera.width, scene.camera.height, prims);
  const Lockstep lockstep = step_in_lockstep(scene, options, s.renderer, events);
  TraceCursor theirs(scene, std::move(events), s.renderer == "raster-naive");
  std::unique_ptr<LoopCursor> ours = make_loop_cursor(s.renderer, scene, options);
  ours->advance(StepUnit::Outer, s.outer);
  ours->advance(StepUnit::Inner, s.inner);
  const CursorPosition at = ours->position();
  theirs.replay_before(at.phase == CursorPhase::Loop ? at.outer : at.outer_total,
                       at.phase == CursorPhase::Loop ? at.inner : 0);
  if (!s.out.empty()) {
    std::vector<std::string> inputs(scene.input_files.begin(), scene.input_files.end());
    inputs.push_back(s.trace);
    OutputSet set(inputs);
    set.add(s.out, png_bytes(side_by_side({{caption(theirs, s.zoom), cursor_image(theirs, s.zoom)},
                                           {caption(*ours, s.zoom), cursor_image(*ours, s.zoom)}},
                                          CaptionFit::ClipToPanel)));
    set.commit();
  }
  if (s.json) {
    nlohmann::ordered_json j = {{"yours", side_json(theirs)},
                                {"ours", side_json(*ours)},
                                {"lockstep",
                                 {{"loop", lockstep.loop},
                                  {"theirs", lockstep.theirs},
                                  {"ours", lockstep.ours},
                                  {"matched", lockstep.matched},
                                  {"in_lockstep", lockstep.in_lockstep()},
                                  {"their_test", test_json(lockstep.their_test)},
                                  {"our_test", test_json(lockstep.our_test)}}}};
    std::cout << j.dump(2) << std::endl;
  } else {
    std::cout << "your trace at test " << theirs.replayed() << " of " << lockstep.theirs << ", " << s.renderer
              << " at outer " << at.outer << ", inner " << at.inner << "; " << lockstep.line() << "\n";
    if (!s.out.empty()) std::cout << "wrote " << s.out << "\n";
  }
  return 0;
}

}  // namespace rastray::cli
