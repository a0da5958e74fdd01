#include "viewer/lesson_numbers.h"

#include <cmath>
#include <cstdio>

#include "common/image/cost_image.h"
#include "compare/diff.h"

namespace rastray::viewer {

namespace {
nlohmann::json counters_json(const Counters& k) {
  return {{"intersection_tests", k.intersection_tests}, {"depth_tests_passed", k.depth_tests_passed},
          {"depth_tests_failed", k.depth_tests_failed}, {"shadow_rays", k.shadow_rays},
          {"bvh_nodes_visited", k.bvh_nodes_visited},   {"triangles_setup", k.triangles_setup},
          {"triangles_culled", k.triangles_culled},     {"block_tests", k.block_tests}};
}

// One side as summary.json's "left" has it: covered pixels, the counters, the cost maps' figures per kind.
nlohmann::json side_numbers(const FrameBuffer& f) {
  nlohmann::json j = {{"covered", f.covered_count()}, {"counters", counters_json(f.counters)}};
  if (!f.cost.recorded()) return j;
  nlohmann::json cost = nlohmann::json::object();
  for (int k = 0; k < kCostKinds; ++k) {
    const CountPerPixel& counts = f.cost.per_pixel[size_t(k)];
    if (counts.empty()) continue;
    CostFigures c = cost_figures(counts);
    cost[std::string(kCostKindNames[size_t(k)])] = {
        {"mean", c.mean}, {"p99", c.p99}, {"max", c.max}, {"total", c.total}};
  }
  j["cost"] = cost;
  return j;
}

// "54271" -> "54 271" with U+202F (narrow no-break space) between the groups.
std::string grouped(long long v) {
  std::string digits = std::to_string(v < 0 ? -v : v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += "\u202f";
    out += digits[i];
  }
  return (v < 0 ? "-" : "") + out;
}
}  // namespace

nlohmann::json compare_numbers(const FrameBuffer& left, const FrameBuffer& right, const MismatchReport* classes) {
  nlohmann::json j = {
      {"diff", to_json(diff(left, right))}, {"left", side_numbers(left)}, {"right", side_numbers(right)}};
  if (classes) {
    j["mismatch_classes"] = to_json(*classes);
    j["diff"]["referee"] = referee_json(*classes);
    j["diff"]["referee_by_kind"] = referee_by_kind_json(*classes);
    j["diff"]["depth_mismatch"] = classes->depth_mismatch;
  }
  return j;
}

nlohmann::json cursor_numbers(const LoopCursor& c) {
  CursorPosition p = c.position();
  return {{"outer", p.outer},
          {"outer_total", p.outer_total},
          {"work", c.work()},
          {"covered", c.frame().covered_count()},
          {"counters", counters_json(c.frame().counters)}};
}

namespace {
// The value at `path`, or nullptr.
const nlohmann::json* value_at(const nlohmann::json& numbers, const std::string& path) {
  const nlohmann::json* at = &numbers;
  if (path.starts_with("lab.")) {
    if (!numbers.contains("lab") || !numbers["lab"].contains(path.substr(4))) return nullptr;
    return &numbers["lab"][path.substr(4)];
  }
  for (size_t start = 0; start <= path.size();) {
    size_t dot = std::min(path.find('.', start), path.size());
    std::string key = path.substr(start, dot - start);
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
    start = dot + 1;
  }
  return at;
}
}  // namespace

bool yes_no_at(const nlohmann::json& numbers, const std::string& path) {
  const nlohmann::json* at = value_at(numbers, path);
  return at && at->is_boolean();
}

std::optional<double> number_at(const nlohmann::json& numbers, const std::string& path) {
  const nlohmann::json* at = value_at(numbers, path);
  if (!at) return std::nullopt;
  if (at->is_boolean()) return at->get<bool>() ? 1.0 : 0.0;
  if (at->is_number()) return at->get<double>();
  if (at->is_string() && at->get<std::string>() == "inf") return INFINITY;  // summary.json's infinity (PSNR)
  return std::nullopt;
}

bool needs_classes(const std::string& path) {
  return path.starts_with("mismatch_classes.") || path.starts_with("diff.referee") || path == "diff.depth_mismatch";
}

std::string callout_number(std::optional<double> v, bool yes_no) {
  if (!v) return "n/a";
  if (yes_no) return *v != 0 ? "yes" : "no";
  if (std::isinf(*v)) return *v > 0 ? "∞" : "−∞";
  if (std::isnan(*v)) return "NaN";
  if (*v == std::round(*v) && std::abs(*v) < 1e15) return grouped((long long)*v);
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", *v);
  return text;
}

std::string filled_caption(const std::string& caption, const nlohmann::json& numbers) {
  std::string out;
  size_t at = 0;
  for (size_t open = caption.find('{'); open != std::string::npos; open = caption.find('{', at)) {
    size_t close = caption.find('}', open);
    if (close == std::string::npos) break;
    const std::string path = caption.substr(open + 1, close - open - 1);
    out += caption.substr(at, open - at);
    out += numbers.is_null() ? "…" : callout_number(number_at(numbers, path), yes_no_at(numbers, path));
    at = close + 1;
  }
  return out + caption.substr(at);
}

std::string callout_text(std::optional<double> before, std::optional<double> now, const std::string& unit,
                         bool yes_no) {
  std::string text = (before ? callout_number(before, yes_no) + " → " : "") + callout_number(now, yes_no);
  return unit.empty() ? text : text + " " + unit;
}

}  // namespace rastray::viewer
