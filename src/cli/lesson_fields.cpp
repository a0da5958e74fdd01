#include "cli/lesson_fields.h"

#include <algorithm>
#include <cmath>

#include "cli/cli_common.h"
#include "cli/lesson_callouts.h"
#include "common/shading/option_settings.h"
#include "common/util/errors.h"
#include "common/util/number_text.h"
#include "compare/mismatch.h"
#include "viewer/viewer.h"

namespace rastray::cli {

const std::vector<std::string> kStateFields = {"tab",    "scene",     "left",       "right",     "size",
                                               "set",    "left_set",  "right_set",  "show_left", "show_right",
                                               "diff",   "structure", "step_outer", "lockstep",  "probe",
                                               "camera", "handles",   "highlight",  "callout"};
const std::vector<std::string> kStepOwnFields = {"caption"};

std::string LessonReader::where(const std::string& field) const {
  auto at = origin_.find(field);
  std::string step = at != origin_.end() && at->second > 0 ? ": step " + std::to_string(at->second) : "";
  return file_ + step + ": field \"" + field + "\"";
}

void LessonReader::fail(const std::string& field, const std::string& expected) const {
  throw InputError(where(field) + ": expected " + expected);
}

std::string LessonReader::text(const char* field, const std::string& fallback) const {
  if (!has(field)) return fallback;
  if (!j_[field].is_string()) fail(field, "a string");
  return j_[field].get<std::string>();
}

std::string LessonReader::one_of(const char* field, const std::string& fallback,
                                 const std::vector<std::string>& choices) const {
  std::string v = text(field, fallback);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string words;
  for (const std::string& c : choices) words += (words.empty() ? "" : ", ") + c;
  fail(field, "one of " + words + ", got \"" + shown_text(v) + "\"");
}

long long LessonReader::integer(const char* field, long long fallback, long long lo, long long hi) const {
  if (!has(field)) return fallback;
  if (!j_[field].is_number_integer() || j_[field].get<long long>() < lo || j_[field].get<long long>() > hi)
    fail(field, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return j_[field].get<long long>();
}

bool LessonReader::flag(const char* field) const {
  if (!has(field)) return false;
  if (!j_[field].is_boolean()) fail(field, "true or false");
  return j_[field].get<bool>();
}

std::vector<std::string> LessonReader::texts(const char* field) const {
  std::vector<std::string> out;
  if (!has(field)) return out;
  if (!j_[field].is_array()) fail(field, "an array of \"KEY=VALUE\" strings");
  for (const auto& v : j_[field]) {
    if (!v.is_string()) fail(field, "an array of \"KEY=VALUE\" strings");
    out.push_back(v.get<std::string>());
  }
  return out;
}

namespace {

// "compare", "playground[:TEST]" or "lab:PAGE[:stiff]".
void read_tab(const LessonReader& r, viewer::LessonStep& s) {
  std::string tab = r.text("tab", "compare");
  s.tab = tab.substr(0, tab.find(':'));
  std::string rest = tab.find(':') == std::string::npos ? "" : tab.substr(tab.find(':') + 1);
  if (s.tab == "compare" && rest.empty()) return;
  if (s.tab == "playground") {
    s.page = rest;
    return;
  }
  if (s.tab != "lab") r.fail("tab", "compare, playground[:TEST] or lab:PAGE[:stiff], got \"" + shown_text(tab) + "\"");
  s.page = rest.substr(0, rest.find(':'));
  s.lab_stiff = rest.ends_with(":stiff");
  if (!viewer::is_lab_page(s.page)) r.fail("tab", "a lab page (lab:raysphere, ...), got \"" + shown_text(tab) + "\"");
}

void read_scene_and_loops(const LessonReader& r, const std::filesystem::path& scenes, viewer::LessonStep& s) {
  std::string scene = r.text("scene", "default");
  if (scene != "default") {
    // Under assets/scenes/, else beside the lesson file (a lesson's own scenes: assets/lessons/scenes/).
    std::filesystem::path p =
        std::filesystem::path(scene).is_absolute() ? std::filesystem::path(scene) : scenes / scene;
    if (!std::filesystem::is_regular_file(p)) p = std::filesystem::path(r.file()).parent_path() / scene;
    if (!std::filesystem::is_regular_file(p))
      r.fail("scene", "a scene file under assets/scenes or beside the lesson, got \"" + shown_text(scene) + "\"");
    s.scene = p.string();
  }
  s.left = r.text("left", "raster");
  s.right = r.text("right", "raytrace");
  for (const auto& [field, renderer] : {std::pair{"left", s.left}, std::pair{"right", s.right}})
    if (!is_renderer(renderer)) r.fail(field, "a renderer of this build, got \"" + shown_text(renderer) + "\"");
  if (r.has("size")) {
    try {
      std::tie(s.width, s.height) = parse_size(r.text("size", ""), "size");
    } catch (const InputError& e) {
      r.fail("size", std::string("WxH (") + e.what() + ")");
    }
  }
}

void read_settings(const LessonReader& r, const RenderOptions& shared, viewer::LessonStep& s) {
  s.set = r.texts("set");
  s.left_set = r.texts("left_set");
  s.right_set = r.texts("right_set");
  // As the command line's --left-set: "FILE: step 2: "left_set" shadow-epsilon=-1: expected ...".
  auto label = [&](const char* field) {
    std::string w = r.where(field);
    return w.substr(0, w.rfind(": field ")) + ": \"" + field + "\"";
  };
  RenderOptions both = shared;
  apply_settings(both, s.set, label("set"));
  s.render = {both, both};
  apply_settings(s.render[0], s.left_set, label("left_set"));
  apply_settings(s.render[1], s.right_set, label("right_set"));
}

void read_views(const LessonReader& r, viewer::LessonStep& s) {
  const std::vector<std::string> shows = {"colour", "depth", "ids", "cost"};
  s.show_left = r.one_of("show_left", "colour", shows);
  s.show_right = r.one_of("show_right", "colour", shows);
  s.diff_mode = r.one_of("diff", "depth", {"depth", "colour", "mismatch", "referee", "shadows"});
  s.structure_depth = int(r.integer("structure", -1, 0, 12));
  s.step_outer = r.integer("step_outer", -1, 0, 1ll << 40);
  s.lockstep = r.flag("lockstep");
  if (r.has("probe")) {
    const auto& p = r["probe"];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number_integer() || p[0] < 0 ||
        p[1] < 0 || p[0] > 65535 || p[1] > 65535)
      r.fail("probe", "[X, Y], a pixel of the frame");
    s.pin_x = p[0].get<int>();
    s.pin_y = p[1].get<int>();
  }
}

// "camera": {"yaw": degrees, "pitch": degrees, "zoom": wheel clicks}, each optional, from the home view.
void read_camera(const LessonReader& r, viewer::LessonStep& s) {
  if (!r.has("camera")) return;
  const nlohmann::json& c = r["camera"];
  if (!c.is_object()) r.fail("camera", "an object {\"yaw\": degrees, \"pitch\": degrees, \"zoom\": clicks}");
  for (const auto& [key, value] : c.items()) {
    if (key != "yaw" && key != "pitch" && key != "zoom")
      r.fail("camera", "yaw, pitch or zoom, got \"" + shown_text(key) + "\"");
    if (!value.is_number() || std::abs(value.get<double>()) > 360) r.fail("camera", key + " a number from -360 to 360");
  }
  s.camera_yaw = c.value("yaw", 0.0);
  s.camera_pitch = c.value("pitch", 0.0);
  s.camera_zoom = c.value("zoom", 0.0);
}

// "handles": {"q": [1, 2, 3], "ra": 0.5}: a lab page's handles, set over its preset (numbers only here; the
// page says which names it has when it is drawn).
void read_handles(const LessonReader& r, viewer::LessonStep& s) {
  if (!r.has("handles")) return;
  if (s.tab != "lab") r.fail("handles", "no handles outside a lab page (\"tab\": \"lab:PAGE\")");
  const nlohmann::json& h = r["handles"];
  const std::string form = "an object of handle names and numbers or [X, Y] or [X, Y, Z]";
  if (!h.is_object()) r.fail("handles", form);
  for (const auto& [key, value] : h.items()) {
    std::vector<double> v;
    if (value.is_number()) v.push_back(value.get<double>());
    if (value.is_array() && value.size() >= 2 && value.size() <= 3)
      for (const auto& x : value)
        if (x.is_number()) v.push_back(x.get<double>());
    if (v.empty() || (value.is_array() && v.size() != value.size()))
      r.fail("handles", form + ", got " + shown_text(value.dump()) + " for \"" + shown_text(key) + "\"");
    for (double x : v)
      if (!std::isfinite(x) || std::abs(x) > 1e30) r.fail("handles", "finite numbers for \"" + shown_text(key) + "\"");
    s.lab_inputs.push_back({key, v});
  }
}

// "highlight": {"region": [X0, Y0, X1, Y1], "class": "shadow_acne"}, either or both.
void read_highlight(const LessonReader& r, viewer::LessonStep& s) {
  if (!r.has("highlight")) return;
  const nlohmann::json& h = r["highlight"];
  const std::string form = "{\"region\": [X0, Y0, X1, Y1], \"class\": MISMATCH_CLASS}";
  if (!h.is_object()) r.fail("highlight", form);
  for (const auto& [key, value] : h.items()) {
    if (key == "region") {
      bool ok = value.is_array() && value.size() == 4;
      for (size_t i = 0; ok && i < 4; ++i)
        ok = value[i].is_number_integer() && value[i].get<long long>() >= 0 && value[i].get<long long>() <= 65535;
      if (!ok || value[0] > value[2] || value[1] > value[3])
        r.fail("highlight", "\"region\": [X0, Y0, X1, Y1], frame pixels with X0 <= X1 and Y0 <= Y1");
      s.highlight.x0 = value[0].get<int>();
      s.highlight.y0 = value[1].get<int>();
      s.highlight.x1 = value[2].get<int>();
      s.highlight.y1 = value[3].get<int>();
    } else if (key == "class") {
      std::string c = value.is_string() ? value.get<std::string>() : "";
      auto named = std::find(kMismatchNames.begin() + 1, kMismatchNames.end(), c);
      if (named == kMismatchNames.end()) {
        std::string names;
        for (size_t i = 1; i < kMismatchNames.size(); ++i) names += std::string(i > 1 ? ", " : "") + kMismatchNames[i];
        r.fail("highlight", "\"class\": one of " + names + ", got " + shown_text(value.dump()));
      }
      if (s.tab != "compare") r.fail("highlight", "a mismatch class only on the side-by-side tab");
      s.highlight.mismatch_class = c;
    } else {
      r.fail("highlight", "region or class, got \"" + shown_text(key) + "\"");
    }
  }
}

// "callout": {"value": QUANTITY, "words": "acne pixels", "unit": "px", "before": true}.
void read_callout(const LessonReader& r, viewer::LessonStep& s) {
  if (!r.has("callout")) return;
  const nlohmann::json& c = r["callout"];
  if (!c.is_object()) r.fail("callout", "{\"value\": QUANTITY, \"words\": TEXT, \"unit\": TEXT, \"before\": BOOL}");
  for (const auto& [key, value] : c.items()) {
    if (key != "value" && key != "words" && key != "unit" && key != "before")
      r.fail("callout", "value, words, unit or before, got \"" + shown_text(key) + "\"");
    if ((key == "before") != value.is_boolean() || (key != "before" && !value.is_string()))
      r.fail("callout", key == "before" ? "\"before\": true or false" : "\"" + key + "\": a string");
  }
  if (!c.contains("value") || !c.contains("words"))
    r.fail("callout", "\"value\" (the quantity) and \"words\" (what it is, for the class)");
  s.has_callout = true;
  s.callout.value = c["value"].get<std::string>();
  s.callout.words = c["words"].get<std::string>();
  s.callout.unit = c.value("unit", "");
  s.callout.before = c.value("before", false);
  if (std::string problem = callout_problem(s.callout.value, s); !problem.empty())
    r.fail("callout", "\"value\": " + problem + ", got \"" + shown_text(s.callout.value) + "\"");
}

// The numbers a caption quotes, "{PATH}" as a call-out's "value" names them (filled from the frame).
void read_caption_numbers(const LessonReader& r, const viewer::LessonStep& s) {
  const size_t opens = size_t(std::count(s.caption.begin(), s.caption.end(), '{'));
  const size_t closes = size_t(std::count(s.caption.begin(), s.caption.end(), '}'));
  const std::vector<std::string> quoted = viewer::caption_quantities(s.caption);
  if (opens != closes || quoted.size() != opens)
    r.fail("caption", "each number it quotes as {QUANTITY}, with its braces matched");
  for (const std::string& q : quoted)
    if (std::string problem = callout_problem(q, s); !problem.empty())
      r.fail("caption", "{QUANTITY}: " + problem + ", got \"{" + shown_text(q) + "}\"");
}

}  // namespace

viewer::LessonStep read_step(const LessonReader& r, const std::filesystem::path& scenes, const RenderOptions& shared) {
  viewer::LessonStep s;
  s.caption = r.text("caption", "");
  if (s.caption.empty()) r.fail("caption", "one or two sentences for the class");
  read_tab(r, s);
  read_scene_and_loops(r, scenes, s);
  read_settings(r, shared, s);
  read_views(r, s);
  read_camera(r, s);
  read_handles(r, s);
  read_highlight(r, s);
  read_callout(r, s);
  read_caption_numbers(r, s);
  return s;
}

}  // namespace rastray::cli
