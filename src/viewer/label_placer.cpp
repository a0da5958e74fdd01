#include "viewer/label_placer.h"

#include <algorithm>

namespace rastray::viewer {

void LabelPlacer::reset(ImVec2 min, ImVec2 max) {
  min_ = min;
  max_ = max;
  placed_.clear();
}

ImVec2 LabelPlacer::place(ImVec2 at, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  const float line = ImGui::GetTextLineHeight();
  auto inside = [&](ImVec2 p) {
    return ImVec2(std::clamp(p.x, min_.x, std::max(min_.x, max_.x - size.x)),
                  std::clamp(p.y, min_.y, std::max(min_.y, max_.y - size.y)));
  };
  auto free = [&](ImVec2 p) {
    for (const ImVec4& r : placed_)
      if (p.x < r.z && r.x < p.x + size.x && p.y < r.w && r.y < p.y + size.y) return false;
    return true;
  };
  ImVec2 chosen = inside(at);
  for (float shift : {0.0f, 1.0f, -1.0f, 2.0f, -2.0f, 3.0f}) {
    const ImVec2 p = inside(ImVec2(at.x, at.y + shift * line));
    if (free(p)) {
      chosen = p;
      break;
    }
  }
  placed_.push_back(ImVec4(chosen.x, chosen.y, chosen.x + size.x, chosen.y + size.y));
  return chosen;
}

}  // namespace rastray::viewer
