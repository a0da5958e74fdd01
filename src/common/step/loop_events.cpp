#include "common/step/loop_events.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"

namespace rastray {

const char* event_name(EventKind kind) {
  switch (kind) {
    case EventKind::Visit:
      return "visit";
    case EventKind::Coverage:
      return "coverage";
    case EventKind::Depth:
      return "depth";
    case EventKind::Write:
      return "write";
    case EventKind::Shadow:
      return "shadow";
  }
  return "?";
}

namespace {
const char* outcome_name(const LoopEvent& e) {
  switch (e.kind) {
    case EventKind::Visit:
      return e.node >= 0 ? "entered" : nullptr;  // a triangle or pixel visit has no outcome
    case EventKind::Coverage:
      return "covered";
    case EventKind::Depth:
      return "passed";
    case EventKind::Write:
      return nullptr;
    case EventKind::Shadow:
      return "occluded";
  }
  return nullptr;
}
}  // namespace

std::string event_json(const LoopEvent& e) {
  nlohmann::ordered_json j;
  j["event"] = event_name(e.kind);
  j["work"] = e.work;
  if (e.prim != kNoPrim) j["prim"] = e.prim;
  if (e.triangle >= 0) j["triangle"] = e.triangle;
  if (e.node >= 0) j["node"] = e.node;
  if (e.x >= 0) j["x"] = e.x;
  if (e.y >= 0) j["y"] = e.y;
  if (e.light >= 0) j["light"] = e.light;
  if (const char* name = outcome_name(e)) j[name] = e.outcome;
  if (std::isfinite(e.t)) j["t"] = e.t;
  if (std::isfinite(e.depth)) j["depth"] = e.depth;
  return j.dump();
}

std::string events_jsonl(const EventTrace& trace) {
  std::string text;
  for (const LoopEvent& e : trace.events()) {
    text += event_json(e);
    text += '\n';
  }
  return text;
}

void write_events_jsonl(const std::filesystem::path& path, const EventTrace& trace) {
  std::string text = events_jsonl(trace);
  write_file_atomically(path, text.data(), text.size());
}

}  // namespace rastray
