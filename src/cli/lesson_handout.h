// The handout of a lesson: one self-contained HTML page (its style inline; no script, no external CSS or
// fonts) with each step's caption, call-out and panels, readable on screen and printed, the panels as PNGs
// beside it (for slides, too), and numbers.json with every step's numbers and the commands that give them.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cli/lesson_render.h"
#include "viewer/lesson.h"

namespace rastray::cli {

struct HandoutFile {
  std::string name;  // in the output folder: index.html, numbers.json, step-01-left.png, ...
  std::vector<uint8_t> bytes;
};

// Every file of the handout (`steps` rendered from `lesson`, in order).
std::vector<HandoutFile> handout_files(const viewer::Lesson& lesson, const std::vector<RenderedStep>& steps);
// Renders every step of `lesson` (threads: 0 for all cores) and writes the handout into the folder `out` as
// one output set; a step the renders refuse is an InputError naming the file and the step. Returns 0.
int write_handout(const viewer::Lesson& lesson, const std::string& out, int threads);
// Is `name` a file a handout writes (the output folder's manifest removes the old ones not written again)?
bool is_handout_file(const std::string& name);

}  // namespace rastray::cli
