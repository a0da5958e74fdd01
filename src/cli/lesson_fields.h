// The fields of a lesson step, read one by one from a JSON object so that an error names the file, the step
// and the field (docs/lessons.md lists them). cli/lessons.cpp builds each step's object -- the step before,
// with this step's fields put over it -- and reads it with these.
#pragma once
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/shading/render_options.h"
#include "viewer/lesson.h"

namespace rastray::cli {

// The fields a step may set (its state), and the ones a step never inherits (its words).
extern const std::vector<std::string> kStateFields;
extern const std::vector<std::string> kStepOwnFields;  // caption

class LessonReader {
 public:
  // `j`: the step's object; `origin`: for each field, the step that set it (0: the lesson's top level).
  LessonReader(const nlohmann::json& j, std::string file, const std::map<std::string, int>& origin)
      : j_(j), file_(std::move(file)), origin_(origin) {}

  // "FILE: step 2: field \"probe\"" (or "FILE: field \"probe\"" for one set at the top level).
  std::string where(const std::string& field) const;
  [[noreturn]] void fail(const std::string& field, const std::string& expected) const;
  bool has(const char* field) const { return j_.contains(field) && !j_[field].is_null(); }
  const nlohmann::json& operator[](const char* field) const { return j_[field]; }

  std::string text(const char* field, const std::string& fallback) const;
  std::string one_of(const char* field, const std::string& fallback, const std::vector<std::string>& choices) const;
  long long integer(const char* field, long long fallback, long long lo, long long hi) const;
  bool flag(const char* field) const;
  std::vector<std::string> texts(const char* field) const;
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& j_;
  std::string file_;
  const std::map<std::string, int>& origin_;
};

// Reads one complete step (the scene path is resolved against `scenes`; `shared` are the command line's
// render options, under the step's own). Throws InputError naming the file, the step and the field.
viewer::LessonStep read_step(const LessonReader& r, const std::filesystem::path& scenes, const RenderOptions& shared);

}  // namespace rastray::cli
