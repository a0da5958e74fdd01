#include "cli/lessons.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "common/shading/option_settings.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/number_text.h"
#include "rastray/build_features.h"

namespace rastray::cli {

namespace {

constexpr uint64_t kMaxLessonBytes = 1 << 20;  // a lesson is a few hundred bytes of text

// The lesson's fields: what each may hold, read one by one so an error names its field.
struct LessonReader {
  const nlohmann::json& j;
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw InputError(file + ": field \"" + field + "\": expected " + expected);
  }
  std::string text(const char* field, const std::string& fallback) const {
    if (!j.contains(field)) return fallback;
    if (!j[field].is_string()) fail(field, "a string");
    return j[field].get<std::string>();
  }
  std::string one_of(const char* field, const std::string& fallback, const std::vector<std::string>& choices) const {
    std::string v = text(field, fallback);
    if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
    std::string words;
    for (const std::string& c : choices) words += (words.empty() ? "" : ", ") + c;
    fail(field, "one of " + words + ", got \"" + v + "\"");
  }
  long long integer(const char* field, long long fallback, long long lo, long long hi) const {
    if (!j.contains(field)) return fallback;
    if (!j[field].is_number_integer() || j[field].get<long long>() < lo || j[field].get<long long>() > hi)
      fail(field, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    return j[field].get<long long>();
  }
  bool flag(const char* field) const {
    if (!j.contains(field)) return false;
    if (!j[field].is_boolean()) fail(field, "true or false");
    return j[field].get<bool>();
  }
  std::vector<std::string> texts(const char* field) const {
    std::vector<std::string> out;
    if (!j.contains(field)) return out;
    if (!j[field].is_array()) fail(field, "an array of \"KEY=VALUE\" strings");
    for (const auto& v : j[field]) {
      if (!v.is_string()) fail(field, "an array of \"KEY=VALUE\" strings");
      out.push_back(v.get<std::string>());
    }
    return out;
  }
};

// Where in a lesson the JSON reader stopped, as a field's path ("camera.yaw", "probe[0]"): nlohmann's
// parser says only "number overflow" for a number beyond a double (1e400), not where it was.
class FieldTracker : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string path, token;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return levels_.push_back({false, 0, ""}), true; }
  bool key(string_t& k) override { return levels_.back().key = k, true; }
  bool end_object() override { return levels_.pop_back(), value(); }
  bool start_array(std::size_t) override { return levels_.push_back({true, 0, ""}), true; }
  bool end_array() override { return levels_.pop_back(), value(); }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception&) override {
    token = last_token;
    for (const Level& l : levels_)
      path += l.array ? "[" + std::to_string(l.index) + "]" : (path.empty() ? "" : ".") + l.key;
    return false;
  }

 private:
  struct Level {
    bool array;
    size_t index;  // of the element being read, in an array
    std::string key;  // of the value being read, in an object
  };
  bool value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }
  std::vector<Level> levels_;
};

// The lesson's JSON; a syntax error, or a number no double holds, is an InputError naming the file.
nlohmann::json parse_lesson(const std::string& text, const std::string& name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(name + ": not JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception&) {
    FieldTracker where;
    nlohmann::json::sax_parse(text, &where);
    throw InputError(name + (where.path.empty() ? "" : ": field \"" + shown_text(where.path) + "\"") + ": the number " +
                     shown_text(where.token) + " is out of range, expected a finite number");
  }
}

const std::vector<std::string> kFields = {"title",      "caption",    "tab",        "scene",     "left",
                                          "right",      "size",       "set",        "left_set",  "right_set",
                                          "show_left",  "show_right", "diff",       "structure", "step_outer",
                                          "lockstep",   "probe",      "camera"};

// "compare", "playground[:TEST]" or "lab:PAGE[:stiff]".
void read_tab(const LessonReader& r, viewer::Lesson& l) {
  std::string tab = r.text("tab", "compare");
  l.tab = tab.substr(0, tab.find(':'));
  std::string rest = tab.find(':') == std::string::npos ? "" : tab.substr(tab.find(':') + 1);
  if (l.tab == "compare" && rest.empty()) return;
  if (l.tab == "playground") {
    l.page = rest;
    return;
  }
  if (l.tab != "lab") r.fail("tab", "compare, playground[:TEST] or lab:PAGE[:stiff], got \"" + tab + "\"");
  l.page = rest.substr(0, rest.find(':'));
  l.lab_stiff = rest.ends_with(":stiff");
  if (!viewer::is_lab_page(l.page)) r.fail("tab", "a lab page (lab:raysphere, ...), got \"" + tab + "\"");
}

void read_views(const LessonReader& r, viewer::Lesson& l) {
  const std::vector<std::string> shows = {"colour", "depth", "ids", "cost"};
  l.show_left = r.one_of("show_left", "colour", shows);
  l.show_right = r.one_of("show_right", "colour", shows);
  l.diff_mode = r.one_of("diff", "depth", {"depth", "colour", "mismatch", "referee", "shadows"});
  l.structure_depth = int(r.integer("structure", -1, 0, 12));
  l.step_outer = r.integer("step_outer", -1, 0, 1ll << 40);
  l.lockstep = r.flag("lockstep");
  if (r.j.contains("probe")) {
    const auto& p = r.j["probe"];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number_integer() || p[0] < 0 ||
        p[1] < 0 || p[0] > 65535 || p[1] > 65535)
      r.fail("probe", "[X, Y], a pixel of the frame");
    l.pin_x = p[0].get<int>();
    l.pin_y = p[1].get<int>();
  }
}

// "camera": {"yaw": degrees, "pitch": degrees, "zoom": wheel clicks}, each optional, from the home view.
void read_camera(const LessonReader& r, viewer::Lesson& l) {
  if (!r.j.contains("camera")) return;
  const nlohmann::json& c = r.j["camera"];
  if (!c.is_object()) r.fail("camera", "an object {\"yaw\": degrees, \"pitch\": degrees, \"zoom\": clicks}");
  for (const auto& [key, value] : c.items()) {
    if (key != "yaw" && key != "pitch" && key != "zoom") r.fail("camera", "yaw, pitch or zoom, got \"" + key + "\"");
    if (!value.is_number() || std::abs(value.get<double>()) > 360) r.fail("camera", key + " a number from -360 to 360");
  }
  l.camera_yaw = c.value("yaw", 0.0);
  l.camera_pitch = c.value("pitch", 0.0);
  l.camera_zoom = c.value("zoom", 0.0);
}

}  // namespace

viewer::Lesson read_lesson(const std::filesystem::path& file, const std::filesystem::path& scenes,
                           const RenderOptions& shared) {
  const std::string name = file.string();
  nlohmann::json j = parse_lesson(read_input_file(file, "lesson", kMaxLessonBytes), name);
  if (!j.is_object()) throw InputError(name + ": expected a JSON object of the lesson's fields");
  for (const auto& [key, value] : j.items())
    if (std::find(kFields.begin(), kFields.end(), key) == kFields.end())
      throw InputError(name + ": unknown field \"" + shown_text(key) + "\" (docs/lessons.md lists the fields)");
  LessonReader r{j, name};
  viewer::Lesson l;
  l.file = name;
  l.name = lesson_name(file);
  l.title = r.text("title", l.name);
  l.caption = r.text("caption", "");
  if (l.caption.empty()) r.fail("caption", "two or three sentences for the class");
  read_tab(r, l);
  std::string scene = r.text("scene", "default");
  if (scene != "default") {
    std::filesystem::path p = std::filesystem::path(scene).is_absolute() ? std::filesystem::path(scene) : scenes / scene;
    if (!std::filesystem::is_regular_file(p)) r.fail("scene", "a scene file under assets/scenes, got \"" + scene + "\"");
    l.scene = p.string();
  }
  l.left = r.text("left", "raster");
  l.right = r.text("right", "raytrace");
  for (const auto& [field, renderer] : {std::pair{"left", l.left}, std::pair{"right", l.right}})
    if (!is_renderer(renderer)) r.fail(field, "a renderer of this build, got \"" + renderer + "\"");
  if (j.contains("size")) {
    try {
      std::tie(l.width, l.height) = parse_size(r.text("size", ""), "size");
    } catch (const InputError& e) {
      r.fail("size", std::string("WxH (") + e.what() + ")");
    }
  }
  RenderOptions both = shared;
  apply_settings(both, r.texts("set"), name + ": \"set\"");
  l.render = {both, both};
  apply_settings(l.render[0], r.texts("left_set"), name + ": \"left_set\"");
  apply_settings(l.render[1], r.texts("right_set"), name + ": \"right_set\"");
  read_views(r, l);
  read_camera(r, l);
  return l;
}

std::string lesson_name(const std::filesystem::path& file) {
  std::string stem = file.stem().string();
  size_t digits = stem.find_first_not_of("0123456789");
  return digits != std::string::npos && digits > 0 && stem[digits] == '_' ? stem.substr(digits + 1) : stem;
}

std::vector<viewer::Lesson> read_lessons(const std::filesystem::path& folder, const std::filesystem::path& scenes,
                                         const RenderOptions& shared, std::vector<LessonProblem>& problems) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<viewer::Lesson> lessons;
  for (const auto& f : files) {
    try {
      lessons.push_back(read_lesson(f, scenes, shared));
    } catch (const InputError& e) {
      problems.push_back({lesson_name(f), e.what()});
    }
  }
  return lessons;
}

std::filesystem::path lessons_folder() { return std::filesystem::path(build::kSourceDir) / "assets" / "lessons"; }
std::filesystem::path scenes_folder() { return std::filesystem::path(build::kSourceDir) / "assets" / "scenes"; }

}  // namespace rastray::cli
