#include <cstdio>

#include "viewer/playground/playground_page.h"

namespace rastray::viewer::playground {

void answer(bool yes, const char* yes_text, const char* no_text) {
  ImGui::SetWindowFontScale(1.5f);
  ImGui::TextColored(yes ? ImVec4(0.45f, 0.95f, 0.45f, 1) : ImVec4(1.0f, 0.45f, 0.4f, 1), "%s",
                     yes ? yes_text : no_text);
  ImGui::SetWindowFontScale(1.0f);
}

void number(const char* name, double value) { ImGui::Text("%-18s %+.6g", name, value); }

void sign(const char* name, double naive_value, int exact_sign) {
  const char* s = exact_sign > 0 ? "+ left" : exact_sign < 0 ? "- right" : "0 on the line";
  ImGui::Text("%-18s %+10.6g  exact: %s", name, naive_value, s);
}

std::string format_point(const glm::dvec2& p) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x, p.y);
  return buf;
}

}  // namespace rastray::viewer::playground
