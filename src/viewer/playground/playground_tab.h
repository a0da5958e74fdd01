// The geometry playground tab: the 2D tests of common/geometry, one at a time, with shapes one drags with
// the mouse, the answer, and the quantities the answer was computed from.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "viewer/playground/canvas.h"

struct ImFont;

namespace rastray::viewer {

class PlaygroundTest;

class PlaygroundTab {
 public:
  PlaygroundTab();
  ~PlaygroundTab();
  void draw(float ui_scale, ImFont* mono);
  // Shows the first test whose name contains `name` (lower case); false when there is none.
  bool select(const std::string& name);

 private:
  std::vector<std::unique_ptr<PlaygroundTest>> tests_;
  int current_ = 0;
  Canvas canvas_;
};

}  // namespace rastray::viewer
