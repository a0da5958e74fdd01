// Labels on a figure (the lab's views, the playground's canvas) that neither run into each other nor leave
// the figure: each label drawn is kept for the frame; a new one that would overlap one is moved a line down
// or up (a few tries), and every label is moved inside the figure's rectangle.
#pragma once
#include <imgui.h>
#include <vector>

namespace rastray::viewer {

class LabelPlacer {
 public:
  void reset(ImVec2 min, ImVec2 max);  // a new frame of the figure at this rectangle
  // Where to draw `text` wanted at `at` (its top-left); the place is then taken.
  ImVec2 place(ImVec2 at, const char* text);

 private:
  ImVec2 min_{0, 0}, max_{0, 0};
  std::vector<ImVec4> placed_;  // x0, y0, x1, y1
};

}  // namespace rastray::viewer
