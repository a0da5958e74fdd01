// One lesson step rendered headless for `rastray lesson`: the side-by-side tab's two loops (rendered in full
// as `rastray compare` renders them, or stepped as `rastray step` steps them) or a lab or playground page,
// its panels as pictures, its numbers and the call-out's value, and the command that gives the same numbers.
#pragma once
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image8.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "viewer/lesson.h"

namespace rastray::cli {

struct StepPanel {
  std::string role;  // "left", "right", "diff" or "page"
  std::string title;  // what it shows, in words
  Image8 image;  // enlarged for slides
};

struct RenderedStep {
  std::vector<StepPanel> panels;
  nlohmann::json numbers = nlohmann::json::object();  // lesson_numbers.h's
  std::optional<double> value;  // the call-out's
  bool yes_no = false;  // a yes-or-no value (a lab page's answer)
  std::vector<std::string> facts;  // what the step set up, a line each (the loops, their settings, the probe)
  std::vector<std::string> commands;  // `rastray compare` or `rastray step` lines that give the same numbers
  double seconds = 0;  // to render, classify and draw it
};

// The scenes the steps use, loaded once each (the lesson's inputs are their files).
class SceneCache {
 public:
  const Scene& get(const std::string& path);  // "" : the built-in default scene
  std::vector<std::string> input_files() const;

 private:
  std::map<std::string, std::unique_ptr<Scene>> scenes_;
};

// Renders step `index` of `lesson` with `threads` (0: all cores). Throws InputError for a step the
// renders refuse (a probe outside the frame, a lab handle the page lacks).
RenderedStep render_step(const viewer::Lesson& lesson, size_t index, SceneCache& scenes, int threads);

}  // namespace rastray::cli
