#include "viewer/lab/readout.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rastray::viewer {

std::string indexed(const char* prefix, long long i) {
  std::string s = prefix;  // appended, not "literal" + string: GCC 12 warns falsely (-Wrestrict) on that
  s += std::to_string(i);
  return s;
}

nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%+.12g", v);
  return buf;
}

namespace {
nlohmann::json json_vec(const double* v, int n) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < n; ++i) a.push_back(json_number(v[i]));
  return a;
}
}  // namespace

void Readout::row(const char* key, const std::string& value) {
  const float x0 = ImGui::GetCursorPosX(), gap = ImGui::CalcTextSize("  ").x;
  if (body_) ImGui::PushFont(body_);
  ImGui::TextUnformatted(key);
  if (body_) ImGui::PopFont();
  const float w = ImGui::GetItemRectSize().x;
  key_width_ = std::max(key_width_, w);
  ImGui::SameLine(x0 + std::max(key_column_, w) + gap);
  ImGui::TextUnformatted(value.c_str());
  line_width_ = std::max(line_width_, ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x - x0);
}

void Readout::answer(const char* key, bool yes, const char* yes_text, const char* no_text) {
  if (answer_) ImGui::PushFont(answer_);
  ImGui::PushTextWrapPos(0);
  ImGui::TextColored(yes ? ImVec4(0.45f, 0.95f, 0.45f, 1) : ImVec4(1.0f, 0.45f, 0.4f, 1), "%s",
                     yes ? yes_text : no_text);
  ImGui::PopTextWrapPos();
  if (answer_) ImGui::PopFont();
  values_[key] = yes;
}

void Readout::number(const char* key, double value) {
  row(key, format_number(value));
  values_[key] = json_number(value);
}

void Readout::integer(const char* key, long long value) {
  row(key, std::to_string(value));
  values_[key] = value;
}

void Readout::number_sign(const char* key, double value, int exact_sign) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%-19s exact %+d", format_number(value).c_str(), exact_sign);
  row(key, buf);
  values_[key] = json_number(value);
  values_[std::string(key) + " sign"] = exact_sign;
}

void Readout::flag(const char* key, bool value, const char* yes_text, const char* no_text) {
  row(key, value ? yes_text : no_text);
  values_[key] = value;
}

void Readout::vec(const char* key, const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  row(key, buf);
  values_[key] = json_vec(&v.x, 3);
}

void Readout::vec(const char* key, const glm::dvec2& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", v.x, v.y);
  row(key, buf);
  values_[key] = json_vec(&v.x, 2);
}

void Readout::missing(const char* key, const char* why) {
  row(key, std::string("-- ") + why);
  values_[key] = nullptr;
}

void Readout::raw(const char* key, nlohmann::json value) { values_[key] = std::move(value); }

void Readout::input(const char* key, const glm::dvec3& v) { inputs_[key] = json_vec(&v.x, 3); }
void Readout::input(const char* key, const glm::dvec2& v) { inputs_[key] = json_vec(&v.x, 2); }
void Readout::input(const char* key, const double& v) { inputs_[key] = json_number(v); }

const std::vector<double>* HandleOverrides::take(const char* key, size_t size) {
  used.resize(values.size(), false);
  for (size_t i = 0; i < values.size(); ++i) {
    if (values[i].first != key) continue;
    used[i] = true;
    if (values[i].second.size() == size) return &values[i].second;
    if (problem.empty())
      problem = "handle \"" + values[i].first + "\" takes " + std::to_string(size) + " number" + (size > 1 ? "s" : "");
  }
  return nullptr;
}

void Readout::input(const char* key, glm::dvec3& v) {
  if (const std::vector<double>* o = overrides_ ? overrides_->take(key, 3) : nullptr) v = {(*o)[0], (*o)[1], (*o)[2]};
  input(key, static_cast<const glm::dvec3&>(v));
}
void Readout::input(const char* key, glm::dvec2& v) {
  if (const std::vector<double>* o = overrides_ ? overrides_->take(key, 2) : nullptr) v = {(*o)[0], (*o)[1]};
  input(key, static_cast<const glm::dvec2&>(v));
}
void Readout::input(const char* key, double& v) {
  if (const std::vector<double>* o = overrides_ ? overrides_->take(key, 1) : nullptr) v = (*o)[0];
  input(key, static_cast<const double&>(v));
}
void Readout::input(const char* key, int& v) {
  if (const std::vector<double>* o = overrides_ ? overrides_->take(key, 1) : nullptr) v = int(std::lround((*o)[0]));
  inputs_[key] = v;
}

void Readout::heading(const char* text) {
  ImGui::Separator();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  if (body_) ImGui::PushFont(body_);
  ImGui::TextWrapped("%s", text);
  if (body_) ImGui::PopFont();
  ImGui::PopStyleColor();
}

void Readout::note(const char* text) {
  if (body_) ImGui::PushFont(body_);
  ImGui::TextWrapped("%s", text);
  if (body_) ImGui::PopFont();
}

}  // namespace rastray::viewer
