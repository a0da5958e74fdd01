// A lesson step's numbers: what its call-out names, computed from the step's frames with the same functions
// and under the same names as `rastray compare`'s summary.json (diff, mismatch_classes, left/right counters
// and cost), from the stepping cursors as `rastray step` reports them (left.step, right.step), or from a lab
// page's readout (lab). The viewer computes them live; `rastray lesson` from its headless renders.
// No GL or ImGui: both use it.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/step/loop_cursor.h"
#include "compare/mismatch.h"

namespace rastray::viewer {

// {"diff": ..., "left": {"covered", "counters", "cost"}, "right": ...} of two complete frames; with `classes`
// also "mismatch_classes" and diff's "referee", "referee_by_kind" and "depth_mismatch" (as compare writes them).
nlohmann::json compare_numbers(const FrameBuffer& left, const FrameBuffer& right, const MismatchReport* classes);
// {"outer", "outer_total", "work", "covered", "counters"} of a stepping cursor, as `rastray step --json`.
nlohmann::json cursor_numbers(const LoopCursor& cursor);

// The call-out's value: the number at `path` ("diff.referee.left_right"; "lab.NAME" takes the rest whole, a
// lab key may hold dots) in `numbers`, or nothing when it is missing or not a number.
std::optional<double> number_at(const nlohmann::json& numbers, const std::string& path);
// Is the value at `path` a yes or no (a lab page's answer)? Then the call-out says "yes" or "no".
bool yes_no_at(const nlohmann::json& numbers, const std::string& path);
// Does the call-out need the referee's classes (the costly part)?
bool needs_classes(const std::string& path);

// A number for the class: whole numbers grouped by thousands with narrow spaces ("54 271"), others to four
// significant digits ("0.0123", "3.5e-18"); "yes" or "no" for a yes-or-no value; "n/a" for none.
std::string callout_number(std::optional<double> v, bool yes_no = false);
// The caption with each "{PATH}" replaced by callout_number of the value in `numbers` ("…" while `numbers` is
// null, being computed): a caption's numbers come from the frame, never from the text.
std::string filled_caption(const std::string& caption, const nlohmann::json& numbers);
// "54 271 → 12 px" (with the previous step's value) or "12 px".
std::string callout_text(std::optional<double> before, std::optional<double> now, const std::string& unit,
                         bool yes_no = false);

}  // namespace rastray::viewer
