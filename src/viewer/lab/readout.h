// The numbers beside a lab page's view: each line is drawn (its name in the body type, its value in the mono
// font, in a column as wide as the longest name of the last frame) and recorded under its key, so the
// screenshot's sidecar holds exactly the values shown (full precision; NaN and infinities as null) and a test
// can hold them to the geometry library.
#pragma once
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

struct ImFont;

namespace rastray::viewer {

// Handles a lesson step sets over a page's preset (lesson.h's lab_inputs): the next draw's input() calls
// take them, by name. A name no input() took, or a value of the wrong size, is the step's error.
struct HandleOverrides {
  std::vector<std::pair<std::string, std::vector<double>>> values;
  std::vector<bool> used;
  std::string problem;  // the first value of the wrong size, in words
  // Takes the value for `key` if there is one of `size` numbers (else notes the problem); nullptr if none.
  const std::vector<double>* take(const char* key, size_t size);
};

class Readout {
 public:
  Readout() = default;
  // `body`, `answer`: the fonts of the names and of the answer (the mono font is the current one);
  // `key_column`: where the values start (the widest name of the last frame; 0: as they come).
  Readout(ImFont* body, ImFont* answer, float key_column) : body_(body), answer_(answer), key_column_(key_column) {}
  // The answer in large coloured words (green yes, red no), recorded as a boolean.
  void answer(const char* key, bool yes, const char* yes_text, const char* no_text);
  void number(const char* key, double value);
  void integer(const char* key, long long value);
  // A rounded value and its exact sign on one line: recorded as `key` and `key sign`.
  void number_sign(const char* key, double value, int exact_sign);
  void flag(const char* key, bool value, const char* yes_text = "yes", const char* no_text = "no");
  void vec(const char* key, const glm::dvec3& v);
  void vec(const char* key, const glm::dvec2& v);
  void missing(const char* key, const char* why);  // shown as "key  -- why", recorded as null
  void raw(const char* key, nlohmann::json value);  // recorded only (lists, indices)

  // The page's configuration (its handles), recorded under "inputs" and not drawn. Given the page's own
  // variable, the input first takes a value a lesson step set for it (set_overrides).
  void input(const char* key, const glm::dvec3& v);
  void input(const char* key, const glm::dvec2& v);
  void input(const char* key, const double& v);
  void input(const char* key, glm::dvec3& v);
  void input(const char* key, glm::dvec2& v);
  void input(const char* key, double& v);
  void input(const char* key, int& v);
  void set_overrides(HandleOverrides* overrides) { overrides_ = overrides; }

  void heading(const char* text);  // a separator and a dim title
  void note(const char* text);  // wrapped prose, not recorded

  const nlohmann::json& values() const { return values_; }
  const nlohmann::json& inputs() const { return inputs_; }
  // The widest name drawn, and the widest line (name and value), for the next frame's columns.
  float key_width() const { return key_width_; }
  float line_width() const { return line_width_; }

 private:
  void row(const char* key, const std::string& value);  // a name and its value on one line

  ImFont* body_ = nullptr;
  ImFont* answer_ = nullptr;
  float key_column_ = 0, key_width_ = 0, line_width_ = 0;
  nlohmann::json values_ = nlohmann::json::object(), inputs_ = nlohmann::json::object();
  HandleOverrides* overrides_ = nullptr;
};

// prefix followed by the number i ("a" 2: "a2"), for the names of handles and keys.
std::string indexed(const char* prefix, long long i);
// A double for the JSON: itself when finite, null otherwise.
nlohmann::json json_number(double v);
// A number as the readout shows it: 12 significant digits, "inf", "nan".
std::string format_number(double v);

}  // namespace rastray::viewer
