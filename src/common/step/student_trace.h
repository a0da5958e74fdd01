// A student's trace of their own loop (docs/grading.md, "What a student's program writes"): trace.jsonl, one
// JSON object a line, one test of the loop each: outer, inner (the loops' indices), x, y, prim, t, accepted.
// Read here so that `rastray grade`, `rastray step --left-trace` and the viewer read it the same way.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace rastray {

// One test of the student's loop.
struct TraceEvent {
  int64_t outer = 0, inner = 0;  // the loops' indices: (primitive, pixel) for a rasterizer, (pixel, primitive)
  int x = 0, y = 0;
  uint32_t prim = 0;  // 0xFFFFFFFF when the line gave a negative id
  double t = 0;  // as the student wrote it (NaN when absent): the ray parameter, or the kits' rasterizer's depth
  bool accepted = false;  // the test replaced the pixel's closest hit
  uint64_t line = 0;  // the line of the file it was read from
};

// The most lines a trace may have: far beyond a small frame's loops (127 x 95 x 14 primitives is 169 000).
inline constexpr size_t kMaxStudentTraceEvents = size_t(1) << 24;

// Reads a trace (at most `max_events` events, each line at most 4 KiB); throws InputError naming the file and
// the line.
std::vector<TraceEvent> read_trace(const std::filesystem::path& file, size_t max_events = kMaxStudentTraceEvents);

// Checks that every event names a pixel of a width x height frame and one of the scene's `primitives`;
// throws InputError naming the file and the line of the first that does not.
void check_trace_fits(const std::vector<TraceEvent>& trace, const std::filesystem::path& file, int width, int height,
                      uint32_t primitives);

}  // namespace rastray
