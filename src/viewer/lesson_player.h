// The lesson being played in the viewer: which lesson and step is open, the keys that walk the steps (left
// and right arrows; Page Down / Page Up walk the lessons, in viewer_app.cpp), and above the panels the
// title, the step's caption and its call-out -- the number that matters in large type, computed live from
// what the viewer shows (lesson_numbers.h: from both final frames, off the UI thread; from the stepping
// cursors; from the lab page's readout).
#pragma once
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "common/image/framebuffer.h"
#include "compare/mismatch.h"
#include "viewer/lesson.h"

namespace rastray::viewer {

class CompareTab;
class LabTab;

class LessonPlayer {
 public:
  explicit LessonPlayer(const std::vector<Lesson>& lessons) : lessons_(lessons) {}
  ~LessonPlayer();  // waits for a computation under way

  bool playing() const { return lesson_ >= 0; }
  int lesson() const { return lesson_; }
  int step() const { return step_; }
  const Lesson& current() const { return lessons_[size_t(lesson_)]; }
  const LessonStep& state() const { return current().steps[size_t(step_)]; }

  // The viewer opened step `step` of lesson `lesson`.
  void moved_to(int lesson, int step);
  // The step the arrow keys ask for (left: the one before, right: the next), if one was pressed.
  std::optional<int> step_key() const;

  // The call-out's number from what the viewer shows now (the compare tab's final frames or cursors, the lab's
  // readout); call once a frame.
  void update(const CompareTab& compare, const LabTab& lab);
  // Title, step, caption and call-out, wrapped to the window; in the projector layout the caption keeps to
  // three lines (its type down to 0.6 of the UI's).
  void draw(bool present) const;
  // Over the side-by-side tab's panels (after it is drawn): the step's highlighted region and class.
  void draw_highlight(const CompareTab& compare) const;
  // Screenshot mode: is the call-out's number there (or none wanted)?
  bool settled() const {
    return !playing() || ((!state().has_callout || value_.has_value()) &&
                          (caption_quantities(state().caption).empty() || !numbers_.is_null()));
  }
  // For the screenshot's sidecar: the step and the call-out as shown.
  nlohmann::json describe() const;
  std::optional<double> value() const { return value_; }

 private:
  struct Judged {  // the numbers of two final frames, computed off the UI thread
    std::shared_ptr<const FrameBuffer> left, right;
    nlohmann::json numbers;
    MismatchReport classes;
  };
  void update_from_frames(const CompareTab& compare);
  std::optional<double> before() const;
  std::string callout_shown() const;

  const std::vector<Lesson>& lessons_;
  int lesson_ = -1, step_ = 0;
  std::optional<double> value_;
  bool yes_no_ = false;  // the value is a yes or no
  nlohmann::json numbers_;  // the step's numbers as shown (null: being computed), for the caption's
  std::map<std::pair<int, int>, double> seen_;  // each step's last value: the next step's "before"
  std::future<Judged> running_;
  std::shared_ptr<const FrameBuffer> asked_left_, asked_right_;  // the frames running_ (or judged_) is of
  std::optional<Judged> judged_;
};

}  // namespace rastray::viewer
