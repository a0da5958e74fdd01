// Reading typed fields from a JSON object with errors that name the file and the field path.
#pragma once
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace rastray {

class JsonFields {
 public:
  // `where` is "file: path.to.object"; unknown keys are reported into `warnings` by finish().
  JsonFields(const nlohmann::json& object, std::string file, std::string path, std::vector<std::string>& warnings);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback);
  double required_number(const std::string& key);
  int integer(const std::string& key, int fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  glm::dvec3 vec3(const std::string& key, glm::dvec3 fallback);
  glm::dvec3 required_vec3(const std::string& key);
  const nlohmann::json& raw(const std::string& key);  // marks it used; null when absent
  std::string field(const std::string& key) const;  // "file: path.key" for messages
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  // Warns about every key that no accessor asked for.
  void finish();

 private:
  const nlohmann::json& object_;
  std::string file_, path_;
  std::vector<std::string>& warnings_;
  std::set<std::string> used_;
};

// The JSON type name of a value, for "expected a number, got a string" messages.
std::string json_type_name(const nlohmann::json& v);

}  // namespace rastray
