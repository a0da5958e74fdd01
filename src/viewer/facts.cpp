#include "viewer/facts.h"

#include <algorithm>
#include <numeric>

namespace rastray::viewer {

namespace {
// A fact's width on one line: its swatch (a square the line's height, and a gap) and its words.
float item_width(const Fact& f, ImFont* mono) {
  if (f.mono && mono) ImGui::PushFont(mono);
  float w = ImGui::CalcTextSize(f.text.c_str()).x;
  if (f.mono && mono) ImGui::PopFont();
  if (f.swatch) w += ImGui::GetTextLineHeight() + ImGui::GetStyle().ItemSpacing.x;
  return w;
}

float item_wrapped_height(const Fact& f, float width, ImFont* mono) {
  if (f.mono && mono) ImGui::PushFont(mono);
  const float room = f.swatch ? width - ImGui::GetTextLineHeight() - ImGui::GetStyle().ItemSpacing.x : width;
  float h = ImGui::CalcTextSize(f.text.c_str(), nullptr, false, std::max(room, 1.0f)).y;
  if (f.mono && mono) ImGui::PopFont();
  return h;
}

// Lays the line's items out: calls `place(i, x, y_line, wrapped)` for each, returns the number of rows.
template <class Place>
int layout(const FactLine& line, float width, ImFont* mono, Place place) {
  const float gap = ImGui::CalcTextSize("   ").x;
  float x = 0;
  int rows = 0;
  for (size_t i = 0; i < line.items.size(); ++i) {
    const float w = item_width(line.items[i], mono);
    if (i == 0 || x + gap + w > width) {
      ++rows;
      x = 0;
    } else {
      x += gap;
    }
    place(i, x, rows - 1, w > width);
    x += std::min(w, width);
  }
  return rows;
}
}  // namespace

FactLine fact_line(Fact fact, int priority) {
  FactLine line;
  line.items.push_back(std::move(fact));
  line.priority = priority;
  return line;
}

std::string thousands(uint64_t v) {
  std::string digits = std::to_string(v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += "\u202F";  // a narrow no-break space: never wrapped inside
    out += digits[i];
  }
  return out;
}

float fact_line_height(const FactLine& line, float width, ImFont* mono) {
  if (line.custom) return line.custom_height;
  const float spacing = ImGui::GetStyle().ItemSpacing.y, row = ImGui::GetTextLineHeight();
  float h = 0;
  int last_row = -1;
  float row_h = 0;
  layout(line, width, mono, [&](size_t i, float, int r, bool wrapped) {
    if (r != last_row) {
      h += row_h + (last_row >= 0 ? spacing : 0);
      row_h = 0;
      last_row = r;
    }
    row_h = std::max(row_h, wrapped ? item_wrapped_height(line.items[i], width, mono) : row);
  });
  return h + row_h + spacing;
}

void draw_fact_line(const FactLine& line, float width, ImFont* mono) {
  if (line.custom) {
    line.custom(width);
    return;
  }
  const ImVec2 start = ImGui::GetCursorPos();
  const float spacing = ImGui::GetStyle().ItemSpacing.y, row = ImGui::GetTextLineHeight();
  float y = start.y, row_h = 0;
  int last_row = -1;
  layout(line, width, mono, [&](size_t i, float x, int r, bool wrapped) {
    const Fact& f = line.items[i];
    if (r != last_row) {
      if (last_row >= 0) y += row_h + spacing;
      row_h = 0;
      last_row = r;
    }
    ImGui::SetCursorPos(ImVec2(start.x + x, y));
    ImGui::BeginGroup();
    if (f.swatch) {
      const ImVec2 p = ImGui::GetCursorScreenPos();
      ImGui::GetWindowDrawList()->AddRectFilled(p, ImVec2(p.x + row, p.y + row), f.swatch);
      ImGui::GetWindowDrawList()->AddRect(p, ImVec2(p.x + row, p.y + row), IM_COL32(200, 200, 200, 255));
      ImGui::Dummy(ImVec2(row, row));
      ImGui::SameLine();
    }
    if (f.mono && mono) ImGui::PushFont(mono);
    const ImVec4 colour = f.colour ? ImGui::ColorConvertU32ToFloat4(f.colour)
                          : f.dim  ? ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]
                                   : ImGui::GetStyle().Colors[ImGuiCol_Text];
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    if (wrapped) {
      ImGui::PushTextWrapPos(start.x + width);
      ImGui::TextWrapped("%s", f.text.c_str());  // wider than the column alone: wrapped, never cut
      ImGui::PopTextWrapPos();
    } else {
      ImGui::TextUnformatted(f.text.c_str());
    }
    ImGui::PopStyleColor();
    if (f.mono && mono) ImGui::PopFont();
    ImGui::EndGroup();
    row_h = std::max(row_h, ImGui::GetItemRectSize().y);
    if (!f.tooltip.empty() && ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
      ImGui::TextUnformatted(f.tooltip.c_str());
      if (!f.unit.empty()) ImGui::TextDisabled("unit: %s", f.unit.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  });
  ImGui::SetCursorPos(ImVec2(start.x, y + row_h));
  ImGui::Dummy(ImVec2(0, 0));  // the next line starts an item spacing below
}

std::vector<bool> fit_facts(const FactList& facts, float width, float height, ImFont* mono) {
  std::vector<size_t> order(facts.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return facts[a].priority < facts[b].priority; });
  std::vector<bool> shown(facts.size(), false);
  float used = 0;
  for (size_t i : order) {
    const float h = fact_line_height(facts[i], width, mono);
    if (used + h > height) continue;  // a shorter line of lower priority may still fit
    used += h;
    shown[i] = true;
  }
  return shown;
}

void draw_facts(const FactList& facts, float width, ImFont* mono, const std::vector<bool>& shown) {
  for (size_t i = 0; i < facts.size(); ++i)
    if (shown.empty() || shown[i]) draw_fact_line(facts[i], width, mono);
}

nlohmann::json facts_json(const FactList& facts, const std::vector<bool>& shown) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < facts.size(); ++i)
    for (const Fact& f : facts[i].items)
      out.push_back({{"key", f.key},
                     {"text", f.text},
                     {"unit", f.unit},
                     {"tooltip", f.tooltip},
                     {"value", f.value},
                     {"drawn", shown.empty() || shown[i]}});
  return out;
}

void collect_numbers(const FactList& facts, nlohmann::json& numbers, nlohmann::json& times) {
  for (const FactLine& line : facts)
    for (const Fact& f : line.items)
      if (!f.key.empty() && !f.value.is_null()) (f.timing ? times : numbers)[f.key] = f.value;
}

}  // namespace rastray::viewer
