// The intersection lab tab: the lecture's intersection tests in its order, one page at a time, each with
// handles to drag, a stiff preset, and the lecture's quantities computed by the geometry library.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "viewer/lab/readout.h"
#include "viewer/lab/view3d.h"
#include "viewer/playground/canvas.h"

struct ImFont;

namespace rastray::viewer {

class LabPage;

class LabTab {
 public:
  LabTab();
  ~LabTab();
  // `callout`: the answer's font. `present`: the projector layout (no controls row, no hints; the numbers'
  // column as wide as they need, their lines closer together, the rest for the view).
  void draw(float ui_scale, ImFont* mono, ImFont* callout, bool present);
  // Shows page `name` (kLabPages) in its default or stiff configuration; false when there is none.
  bool select(const std::string& name, bool stiff);
  int page_count() const { return int(pages_.size()); }
  std::string page_name(int i) const;
  // Sets handles of the page shown over its preset (a lesson step's), taken in the next draw; after it,
  // handle_problem() says which were not the page's ("" when all were).
  void set_handles(const std::vector<std::pair<std::string, std::vector<double>>>& handles);
  std::string handle_problem() const;
  // For the screenshot's sidecar: the page, the preset, what the last frame showed, and the view's rectangle.
  nlohmann::json describe() const;

 private:
  void show(int index, bool stiff);
  void draw_controls(float ui_scale);

  std::vector<std::unique_ptr<LabPage>> pages_;
  int current_ = 0;
  Canvas canvas_;
  View3d view_;
  Readout last_;  // the numbers of the last frame drawn
  HandleOverrides handles_;  // a lesson step's, for the next draw
  bool handles_applied_ = true;
  float view_rect_[4] = {0, 0, 0, 0};  // x, y, width, height in window pixels
  float key_column_ = 0, readout_width_ = 0;  // the last frame's widest name and widest line of numbers
};

}  // namespace rastray::viewer
