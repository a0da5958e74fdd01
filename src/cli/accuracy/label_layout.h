// Label placement for the accuracy plot: every point gets its name, no two labels overlap. Points within a
// marker of each other share one label listing their names; each label goes to the nearest free place around
// its point (rings of growing distance, eight directions), with a leader line when it is not beside it.
// Everything in pixels of the plot area, origin at the bottom left.
#pragma once
#include <string>
#include <vector>

namespace rastray::cli {

struct LabelMetrics {
  double width = 0, height = 0;  // the plot area
  double char_width = 6, line_height = 13, marker_radius = 5;
};

struct PlacedLabel {
  double x = 0, y = 0;  // the point the label belongs to (the group's first)
  double left = 0, bottom = 0;  // the text block's lower left corner
  double right = 0, top = 0;
  std::vector<std::string> lines;  // top to bottom
  bool leader = false;  // away from its point: draw a line to it
};

// points[i] in plot-area pixels, names[i] its label.
std::vector<PlacedLabel> layout_labels(const std::vector<std::pair<double, double>>& points,
                                       const std::vector<std::string>& names, const LabelMetrics& m);

}  // namespace rastray::cli
