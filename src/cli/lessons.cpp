#include "cli/lessons.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "cli/lesson_fields.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/number_text.h"
#include "rastray/build_features.h"

namespace rastray::cli {

namespace {

constexpr uint64_t kMaxLessonBytes = 1 << 20;  // a lesson is a few kilobytes of text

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

// The top level: the lesson's title, and either one step's fields or the state every step starts from and
// "steps", each an object of the fields it changes.
std::vector<std::string> top_level_fields() {
  std::vector<std::string> f = kStateFields;
  f.insert(f.end(), kStepOwnFields.begin(), kStepOwnFields.end());
  f.insert(f.end(), {"title", "steps"});
  return f;
}

void refuse_unknown(const nlohmann::json& j, const std::vector<std::string>& known, const std::string& where) {
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InputError(where + ": unknown field \"" + shown_text(key) + "\" (docs/lessons.md lists the fields)");
}

// The steps: each step's object is the one before with this step's fields put over it (a field set to null
// is unset); its caption is its own.
std::vector<viewer::LessonStep> read_steps(const nlohmann::json& j, const std::string& name,
                                           const std::filesystem::path& scenes, const RenderOptions& shared) {
  nlohmann::json state = nlohmann::json::object();
  std::map<std::string, int> origin;
  for (const std::string& f : kStateFields)
    if (j.contains(f)) state[f] = j[f], origin[f] = 0;
  if (!j.contains("steps")) {
    if (j.contains("caption")) state["caption"] = j["caption"];
    return {read_step(LessonReader(state, name, origin), scenes, shared)};
  }
  const nlohmann::json& steps = j["steps"];
  if (!steps.is_array() || steps.empty())
    throw InputError(name + ": field \"steps\": expected an array of one or more step objects");
  if (j.contains("caption"))
    throw InputError(name + ": field \"caption\": with \"steps\", each step has its own caption");
  std::vector<viewer::LessonStep> out;
  std::vector<std::string> step_fields = kStateFields;
  step_fields.insert(step_fields.end(), kStepOwnFields.begin(), kStepOwnFields.end());
  for (size_t i = 0; i < steps.size(); ++i) {
    const std::string where = name + ": step " + std::to_string(i + 1);
    if (!steps[i].is_object()) throw InputError(where + ": expected an object of the fields the step changes");
    refuse_unknown(steps[i], step_fields, where);
    state.erase("caption");
    origin["caption"] = int(i) + 1;  // a step's caption is its own: a missing one is that step's error
    for (const auto& [key, value] : steps[i].items()) state[key] = value, origin[key] = int(i) + 1;
    out.push_back(read_step(LessonReader(state, name, origin), scenes, shared));
    // "before": the step before must call out the same quantity (else "54 271 → 12" compares two things).
    const viewer::LessonStep& now = out.back();
    if (now.has_callout && now.callout.before &&
        (i == 0 || !out[i - 1].has_callout || out[i - 1].callout.value != now.callout.value))
      throw InputError(LessonReader(state, name, origin).where("callout") +
                       ": \"before\" needs the step before to call out the same quantity (\"" + now.callout.value +
                       "\")");
  }
  return out;
}

}  // namespace

viewer::Lesson read_lesson(const std::filesystem::path& file, const std::filesystem::path& scenes,
                           const RenderOptions& shared) {
  const std::string name = file.string();
  nlohmann::json j = parse_lesson(read_input_file(file, "lesson", kMaxLessonBytes), name);
  if (!j.is_object()) throw InputError(name + ": expected a JSON object of the lesson's fields");
  refuse_unknown(j, top_level_fields(), name);
  viewer::Lesson l;
  l.file = name;
  l.name = lesson_name(file);
  if (j.contains("title") && !j["title"].is_string()) throw InputError(name + ": field \"title\": expected a string");
  l.title = j.value("title", l.name);
  l.steps = read_steps(j, name, scenes, shared);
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
