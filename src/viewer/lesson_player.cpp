#include "viewer/lesson_player.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>

#include "renderers/side_description.h"
#include "viewer/compare_tab.h"
#include "viewer/lab/lab_tab.h"
#include "viewer/lesson_numbers.h"

namespace rastray::viewer {

namespace {
constexpr float kCalloutType = 2.4f;  // the call-out's number, in the UI's type scaled up (a projector's)
const ImVec4 kTitleColour(1.0f, 0.85f, 0.45f, 1), kCalloutColour(1.0f, 0.68f, 0.2f, 1);
}  // namespace

LessonPlayer::~LessonPlayer() {
  if (running_.valid()) running_.wait();
}

void LessonPlayer::moved_to(int lesson, int step) {
  lesson_ = lesson;
  step_ = step;
  value_.reset();
  numbers_ = nullptr;
}

std::optional<int> LessonPlayer::step_key() const {
  if (!playing() || ImGui::GetIO().WantTextInput) return std::nullopt;
  const int n = int(current().steps.size());
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow), false) && step_ + 1 < n) return step_ + 1;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow), false) && step_ > 0) return step_ - 1;
  return std::nullopt;
}

// Both final frames judged once (compare's numbers, with the referee's classes when the call-out or the
// highlight needs them), on a thread of their own; the number follows when the judgement arrives.
void LessonPlayer::update_from_frames(const CompareTab& compare) {
  if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    judged_ = running_.get();
  const RenderResult &l = compare.panel(0).result(), &r = compare.panel(1).result();
  // Final: both complete and of one size (after a resize, one panel may have its new frame before the other).
  const bool final = compare.panel(0).complete() && compare.panel(1).complete() && l.frame && r.frame && l.scene &&
                     l.frame->width == r.frame->width && l.frame->height == r.frame->height;
  if (!final) {
    value_.reset();
    numbers_ = nullptr;
    return;
  }
  if (judged_ && judged_->left == l.frame && judged_->right == r.frame) {
    value_ = state().has_callout ? number_at(judged_->numbers, state().callout.value) : std::nullopt;
    yes_no_ = false;
    numbers_ = judged_->numbers;
    return;
  }
  value_.reset();
  numbers_ = nullptr;
  if (running_.valid() || (asked_left_ == l.frame && asked_right_ == r.frame)) return;
  asked_left_ = l.frame;
  asked_right_ = r.frame;
  bool classes =
      (state().has_callout && needs_classes(state().callout.value)) || !state().highlight.mismatch_class.empty();
  for (const std::string& q : caption_quantities(state().caption)) classes = classes || needs_classes(q);
  SideFacts sides{side_description(l.renderer, l.options), side_description(r.renderer, r.options)};
  running_ = std::async(std::launch::async, [left = l.frame, right = r.frame, scene = l.scene, sides, classes] {
    Judged j{left, right, {}, {}};
    if (classes) j.classes = classify_mismatches(*scene, *left, *right, sides, 0);
    j.numbers = compare_numbers(*left, *right, classes ? &j.classes : nullptr);
    return j;
  });
}

void LessonPlayer::update(const CompareTab& compare, const LabTab& lab) {
  if (!playing()) return;
  const LessonStep& s = state();
  if (s.tab == "lab") {
    const nlohmann::json numbers = {{"lab", lab.describe()["numbers"]}};
    value_ = s.has_callout ? number_at(numbers, s.callout.value) : std::nullopt;
    yes_no_ = s.has_callout && yes_no_at(numbers, s.callout.value);
    numbers_ = numbers;
  } else if (s.tab == "compare" && s.step_outer >= 0) {
    const StepSession* stepping = compare.stepping();
    numbers_ = nullptr;
    if (stepping && stepping->cursor(0) && stepping->cursor(1)) {
      numbers_ = {{"left", {{"step", cursor_numbers(*stepping->cursor(0))}}},
                  {"right", {{"step", cursor_numbers(*stepping->cursor(1))}}}};
      if (s.has_callout) value_ = number_at(numbers_, s.callout.value);
    }
  } else if (s.tab == "compare") {
    update_from_frames(compare);
  }
  if (value_) seen_[{lesson_, step_}] = *value_;
}

std::optional<double> LessonPlayer::before() const {
  if (!state().callout.before || step_ == 0) return std::nullopt;
  auto at = seen_.find({lesson_, step_ - 1});
  return at == seen_.end() ? std::nullopt : std::optional<double>(at->second);
}

std::string LessonPlayer::callout_shown() const {
  if (!value_) return "…";  // being computed (both frames final, then the referee)
  return callout_text(before(), value_, state().callout.unit, yes_no_);
}

void LessonPlayer::draw(bool present) const {
  if (!playing()) return;
  const Lesson& l = current();
  const LessonStep& s = state();
  const float width = ImGui::GetContentRegionAvail().x;
  const float callout_width = s.has_callout ? std::max(0.28f * width, 220 * ImGui::GetFontSize() / 16) : 0;
  if (!ImGui::BeginTable("lesson step", s.has_callout ? 2 : 1, ImGuiTableFlags_SizingStretchProp)) return;
  if (s.has_callout) {
    ImGui::TableSetupColumn("caption", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("callout", ImGuiTableColumnFlags_WidthFixed, callout_width);
  }
  // The title and the step on the first line, the caption under them; the call-out beside both.
  ImGui::TableNextColumn();
  ImGui::PushStyleColor(ImGuiCol_Text, kTitleColour);
  ImGui::TextUnformatted(l.title.c_str());
  ImGui::PopStyleColor();
  if (l.steps.size() > 1) {
    ImGui::SameLine();
    ImGui::TextDisabled("step %d of %zu   ← →", step_ + 1, l.steps.size());
  }
  // At most three lines in the projector layout: a long caption in a smaller type (down to 0.6 of it).
  const float room = ImGui::GetContentRegionAvail().x, lines = 3 * ImGui::GetTextLineHeightWithSpacing();
  const std::string caption = filled_caption(s.caption, numbers_);
  const float needed = ImGui::CalcTextSize(caption.c_str(), nullptr, false, room).y;
  ImGui::SetWindowFontScale(present && needed > lines ? std::max(0.6f, std::sqrt(lines / needed)) : 1.0f);
  ImGui::PushTextWrapPos(0);
  ImGui::TextWrapped("%s", caption.c_str());
  ImGui::PopTextWrapPos();
  ImGui::SetWindowFontScale(1.0f);
  if (s.has_callout) {
    ImGui::TableNextColumn();
    // The number in large type; its words beside it, at its foot, when they fit on the line, else below.
    const std::string number = callout_shown();
    const float column = ImGui::GetContentRegionAvail().x, gap = ImGui::GetStyle().ItemSpacing.x;
    ImGui::SetWindowFontScale(kCalloutType);
    const float number_width = ImGui::CalcTextSize(number.c_str()).x, number_height = ImGui::GetTextLineHeight();
    ImGui::PushStyleColor(ImGuiCol_Text, kCalloutColour);
    ImGui::TextUnformatted(number.c_str());
    ImGui::PopStyleColor();
    ImGui::SetWindowFontScale(1.0f);
    if (number_width + gap + ImGui::CalcTextSize(s.callout.words.c_str()).x <= column) {
      ImGui::SameLine();
      ImGui::SetCursorPosY(ImGui::GetCursorPosY() + number_height - ImGui::GetTextLineHeight());
      ImGui::TextUnformatted(s.callout.words.c_str());
    } else {
      ImGui::PushTextWrapPos(0);
      ImGui::TextWrapped("%s", s.callout.words.c_str());
      ImGui::PopTextWrapPos();
    }
  }
  ImGui::EndTable();
}

void LessonPlayer::draw_highlight(const CompareTab& compare) const {
  if (!playing() || state().tab != "compare" || !state().highlight.any()) return;
  const Highlight& h = state().highlight;
  const nlohmann::json panels = compare.describe()["panels"];
  const ImVec2 fb = ImGui::GetIO().DisplayFramebufferScale, origin = ImGui::GetMainViewport()->Pos;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const MismatchReport* classes =
      judged_ && judged_->left == compare.panel(0).result().frame && !judged_->classes.pixel.empty() ? &judged_->classes
                                                                                                     : nullptr;
  for (const nlohmann::json& p : panels) {
    const float s = p["scale"].get<float>() / fb.x;  // screen pixels per frame pixel
    const ImVec2 at(origin.x + p["x"].get<float>() / fb.x, origin.y + p["y"].get<float>() / fb.y);
    auto corner = [&](double x, double y) { return ImVec2(at.x + float(x) * s, at.y + float(y) * s); };
    if (h.x0 >= 0)
      draw->AddRect(corner(h.x0, h.y0), corner(h.x1 + 1, h.y1 + 1), IM_COL32(255, 255, 255, 235), 0, 0,
                    std::max(2.0f, 0.3f * s));
    if (!classes || p["name"] != "diff" || h.mismatch_class.empty()) continue;
    // The class's pixels bright over the diff panel dimmed: one rectangle per run along a row.
    const int w = p["frame_width"], rows = p["frame_height"];
    if (size_t(w) * rows != classes->pixel.size()) continue;
    draw->AddRectFilled(corner(0, 0), corner(w, rows), IM_COL32(0, 0, 0, 150));
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < w;) {
        auto is_class = [&](int xx) {
          return kMismatchNames[size_t(classes->pixel[size_t(y) * w + xx])] == h.mismatch_class;
        };
        if (!is_class(x)) {
          ++x;
          continue;
        }
        int end = x;
        while (end < w && is_class(end)) ++end;
        draw->AddRectFilled(corner(x, y), corner(end, y + 1), IM_COL32(255, 240, 60, 255));
        x = end;
      }
  }
}

nlohmann::json LessonPlayer::describe() const {
  if (!playing()) return nullptr;
  nlohmann::json j = {
      {"index", lesson_},  {"name", current().name},          {"title", current().title},
      {"step", step_ + 1}, {"steps", current().steps.size()}, {"caption", filled_caption(state().caption, numbers_)}};
  if (state().has_callout)
    j["callout"] = {{"value", state().callout.value},
                    {"words", state().callout.words},
                    {"number", value_ ? nlohmann::json(*value_) : nlohmann::json(nullptr)},
                    {"text", callout_shown()}};
  return j;
}

}  // namespace rastray::viewer
