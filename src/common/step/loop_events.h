// What a loop does, one event at a time: the trace a cursor can record (for slides and debugging).
// Events: visit (a triangle, a pixel or a BVH node), coverage test, depth test, frame write, shadow test.
#pragma once
#include <cstdint>
#include <deque>
#include <filesystem>
#include <limits>
#include <string>

#include "common/image/framebuffer.h"

namespace rastray {

enum class EventKind : uint8_t { Visit, Coverage, Depth, Write, Shadow };
const char* event_name(EventKind kind);

struct LoopEvent {
  EventKind kind = EventKind::Visit;
  uint64_t work = 0;  // the cursor's work (tests performed) when the event happened
  uint32_t prim = kNoPrim;  // the primitive concerned, kNoPrim when none
  int64_t triangle = -1;  // the fast rasterizer's triangle index (spheres are many triangles), -1 when none
  int64_t node = -1;  // a BVH node (visit), -1 when none
  int x = -1, y = -1;  // the pixel concerned, -1 when none
  int light = -1;  // shadow: which light
  // coverage: pixel centre inside / ray hit the primitive; depth: passed; visit of a node: its box was entered;
  // shadow: the light is occluded.
  bool outcome = false;
  double t = std::numeric_limits<double>::quiet_NaN();  // ray parameter, when the loop tests rays
  double depth = std::numeric_limits<double>::quiet_NaN();  // eye-space depth, when known
};

// One JSON object (no newline): {"event":"depth","work":12,"prim":3,"x":4,"y":5,"passed":true,"depth":2.5}.
// The outcome is named by the kind: covered, passed, entered, occluded; NaN fields and -1 ids are left out.
std::string event_json(const LoopEvent& e);

// A bounded record of events: keeps the first `limit` or the last `limit`, and counts the ones it let go.
class EventTrace {
 public:
  enum class Keep { First, Last };
  explicit EventTrace(size_t limit, Keep keep = Keep::Last) : limit_(limit), keep_(keep) {}

  void record(const LoopEvent& e) {
    ++seen_;
    if (events_.size() < limit_) {
      events_.push_back(e);
    } else if (keep_ == Keep::Last && limit_ > 0) {
      events_.pop_front();
      events_.push_back(e);
    }
  }
  const std::deque<LoopEvent>& events() const { return events_; }
  uint64_t seen() const { return seen_; }  // recorded or not
  uint64_t dropped() const { return seen_ - events_.size(); }  // not kept because of the limit
  size_t limit() const { return limit_; }

 private:
  size_t limit_;
  Keep keep_;
  uint64_t seen_ = 0;
  std::deque<LoopEvent> events_;
};

// The kept events as JSON lines, one object a line, written atomically.
void write_events_jsonl(const std::filesystem::path& path, const EventTrace& trace);
// The same JSON lines as text, for writing them as part of a result set.
std::string events_jsonl(const EventTrace& trace);

}  // namespace rastray
