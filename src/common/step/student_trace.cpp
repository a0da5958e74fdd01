#include "common/step/student_trace.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/image/file_bytes.h"
#include "common/util/errors.h"

namespace rastray {

namespace {
constexpr size_t kMaxLine = 4096;  // a line is some 100 characters: more is not a trace
std::string at_line(uint64_t n) { return "line " + std::to_string(n) + ": "; }
}  // namespace

std::vector<TraceEvent> read_trace(const std::filesystem::path& file, size_t max_events) {
  std::ifstream in(file);
  if (!in) fail(file, "cannot be opened");
  std::vector<TraceEvent> events;
  std::string line;
  for (uint64_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    if (events.size() == max_events) fail(file, "more than " + std::to_string(max_events) + " events");
    if (line.size() > kMaxLine) fail(file, at_line(n) + "longer than " + std::to_string(kMaxLine) + " characters");
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_object()) fail(file, at_line(n) + "expected one JSON object a line");
    TraceEvent e;
    for (const char* key : {"outer", "inner", "x", "y", "prim"})
      if (!j.contains(key) || !j[key].is_number_integer())
        fail(file, at_line(n) + "\"" + key + "\": expected an integer");
    if (!j.contains("accepted") || !j["accepted"].is_boolean())
      fail(file, at_line(n) + "\"accepted\": expected true or false");
    for (const char* key : {"x", "y"})
      if (std::abs(j[key].get<int64_t>()) > (int64_t(1) << 30))
        fail(file, at_line(n) + "\"" + key + "\": out of range");
    e.outer = j["outer"].get<int64_t>();
    e.inner = j["inner"].get<int64_t>();
    e.x = int(j["x"].get<int64_t>());
    e.y = int(j["y"].get<int64_t>());
    int64_t prim = j["prim"].get<int64_t>();
    e.prim = prim < 0 || prim >= int64_t(0xFFFFFFFFu) ? 0xFFFFFFFFu : uint32_t(prim);
    e.t = j.contains("t") && j["t"].is_number() ? j["t"].get<double>() : std::nan("");
    e.accepted = j["accepted"].get<bool>();
    e.line = n;
    events.push_back(e);
  }
  return events;
}

void check_trace_fits(const std::vector<TraceEvent>& trace, const std::filesystem::path& file, int width, int height,
                      uint32_t primitives) {
  for (const TraceEvent& e : trace) {
    if (e.x < 0 || e.y < 0 || e.x >= width || e.y >= height)
      fail(file, at_line(e.line) + "pixel (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ") is outside the " +
                     std::to_string(width) + "x" + std::to_string(height) + " frame");
    if (e.prim >= primitives)
      fail(file, at_line(e.line) + "\"prim\": expected an id 0.." + std::to_string(primitives - 1) +
                     " (the scene has " + std::to_string(primitives) + " primitives)");
  }
}

}  // namespace rastray
