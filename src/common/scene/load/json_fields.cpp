#include "common/scene/load/json_fields.h"

#include <cmath>

#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"
#include "common/util/warnings.h"

namespace rastray {

std::string json_type_name(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  return "an object";
}

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string path,
                       std::vector<std::string>& warnings)
    : object_(object), file_(std::move(file)), path_(std::move(path)), warnings_(warnings) {
  if (!object_.is_object())
    throw InputError(file_ + ": " + (path_.empty() ? "top level" : path_) + ": expected an object, got " +
                     json_type_name(object_));
}

std::string JsonFields::field(const std::string& key) const {
  // The path is built from shortened names already; a key can be megabytes long (an unknown one).
  return file_ + ": " + (path_.empty() ? shortened(key) : printable(path_) + "." + shortened(key));
}

void JsonFields::fail(const std::string& key, const std::string& expected) const {
  auto it = object_.find(key);
  std::string got = it == object_.end() ? "nothing" : json_type_name(*it);
  // Short numbers, booleans and arrays are clearer shown as they are: "got [0,0,5]".
  if (it != object_.end() && (it->is_number() || it->is_boolean() || it->is_array())) {
    std::string shown = it->dump();
    if (shown.size() <= 40) got = shown;
  }
  throw InputError(field(key) + ": expected " + expected + ", got " + got);
}

bool JsonFields::has(const std::string& key) const { return object_.contains(key); }

const nlohmann::json& JsonFields::raw(const std::string& key) {
  static const nlohmann::json null_value;  // immutable sentinel, not state
  used_.insert(key);
  auto it = object_.find(key);
  return it == object_.end() ? null_value : *it;
}

double JsonFields::number(const std::string& key, double fallback) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_number()) fail(key, "a number");
  double d = v.get<double>();
  if (!fits_float(d)) fail(key, "a finite number (within +-3.4e38)");
  return d;
}

double JsonFields::required_number(const std::string& key) {
  if (!has(key)) fail(key, "a number");
  return number(key, 0);
}

int JsonFields::integer(const std::string& key, int fallback) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_number_integer() || std::abs(v.get<double>()) > 1e9) fail(key, "an integer");
  return v.get<int>();
}

bool JsonFields::boolean(const std::string& key, bool fallback) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_boolean()) fail(key, "true or false");
  return v.get<bool>();
}

std::string JsonFields::string(const std::string& key, const std::string& fallback) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_string()) fail(key, "a string");
  return v.get<std::string>();
}

glm::dvec3 JsonFields::vec3(const std::string& key, glm::dvec3 fallback) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return fallback;
  if (v.is_number()) {  // a single number stands for all three components
    double d = v.get<double>();
    if (!fits_float(d)) fail(key, "finite numbers (within +-3.4e38)");
    return glm::dvec3(d);
  }
  if (!v.is_array() || v.size() != 3) fail(key, "an array of 3 numbers");
  glm::dvec3 r;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number() || !fits_float(v[i].get<double>()))
      fail(key, "an array of 3 finite numbers (within +-3.4e38)");
    r[i] = v[i].get<double>();
  }
  return r;
}

glm::dvec3 JsonFields::required_vec3(const std::string& key) {
  if (!has(key)) fail(key, "an array of 3 numbers");
  return vec3(key, glm::dvec3(0));
}

void JsonFields::finish() {
  RepeatedWarning unknown("unknown fields, ignored");
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (!used_.count(it.key())) unknown.add(field(it.key()) + ": unknown field, ignored");
  }
  unknown.flush_into(warnings_, file_ + ": " + (path_.empty() ? "top level" : printable(path_)));
}

}  // namespace rastray
