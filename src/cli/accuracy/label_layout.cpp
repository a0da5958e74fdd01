#include "cli/accuracy/label_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rastray::cli {

namespace {

struct Box {
  double left, bottom, right, top;
};

double overlap(const Box& a, const Box& b) {
  double w = std::min(a.right, b.right) - std::max(a.left, b.left),
         h = std::min(a.top, b.top) - std::max(a.bottom, b.bottom);
  return w > 0 && h > 0 ? w * h : 0.0;
}

// Names joined by ", " into lines of at most `width` characters (a name longer than that on its own line).
std::vector<std::string> wrap(const std::vector<std::string>& names, size_t width) {
  std::vector<std::string> lines;
  std::string line;
  for (size_t i = 0; i < names.size(); ++i) {
    std::string piece = names[i] + (i + 1 < names.size() ? "," : "");
    if (!line.empty() && line.size() + 1 + piece.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + piece;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::vector<PlacedLabel> layout_labels(const std::vector<std::pair<double, double>>& points,
                                       const std::vector<std::string>& names, const LabelMetrics& m) {
  // Groups: a point within two marker radii of a group's first point joins it (drawn on top of each other).
  struct Group {
    double x, y;
    std::vector<std::string> names;
  };
  std::vector<Group> groups;
  for (size_t i = 0; i < points.size(); ++i) {
    auto [x, y] = points[i];
    auto near = std::find_if(groups.begin(), groups.end(),
                             [&](const Group& g) { return std::hypot(g.x - x, g.y - y) < 2 * m.marker_radius; });
    if (near != groups.end())
      near->names.push_back(names[i]);
    else
      groups.push_back({x, y, {names[i]}});
  }
  // Every marker is an obstacle; labels placed so far are too.
  std::vector<Box> taken;
  for (const auto& [x, y] : points)
    taken.push_back({x - m.marker_radius, y - m.marker_radius, x + m.marker_radius, y + m.marker_radius});
  // The largest blocks first: they have the fewest places to go.
  std::vector<PlacedLabel> labels;
  for (const Group& g : groups) {
    PlacedLabel l;
    l.x = g.x;
    l.y = g.y;
    l.lines = wrap(g.names, 36);
    labels.push_back(l);
  }
  std::vector<size_t> order(labels.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return labels[a].lines.size() > labels[b].lines.size(); });

  // Directions, beside the point first: right, upper right, lower right, above, below, left, upper left, lower left.
  const double dirs[8][2] = {{1, 0}, {0.7, 0.7}, {0.7, -0.7}, {0, 1}, {0, -1}, {-1, 0}, {-0.7, 0.7}, {-0.7, -0.7}};
  const double pad = 2;
  for (size_t k : order) {
    PlacedLabel& l = labels[k];
    size_t longest = 0;
    for (const std::string& s : l.lines) longest = std::max(longest, s.size());
    const double w = double(longest) * m.char_width, h = double(l.lines.size()) * m.line_height;
    Box best{};
    double best_cost = std::numeric_limits<double>::infinity();
    int best_ring = 0;
    for (int ring = 0; ring < 40 && best_cost > 0; ++ring) {
      const double d = m.marker_radius + 3 + ring * m.line_height;
      for (const auto& dir : dirs) {
        // The block's side (or corner) nearest the point sits at distance d in this direction.
        double cx = l.x + dir[0] * d, cy = l.y + dir[1] * d;
        double left = dir[0] > 0.1 ? cx : dir[0] < -0.1 ? cx - w : cx - w / 2;
        double bottom = dir[1] > 0.1 ? cy : dir[1] < -0.1 ? cy - h : cy - h / 2;
        Box b{left, bottom, left + w, bottom + h};
        if (b.left < 0 || b.bottom < 0 || b.right > m.width || b.top > m.height) continue;
        Box padded{b.left - pad, b.bottom - pad, b.right + pad, b.top + pad};
        double cost = 0;
        for (const Box& t : taken) cost += overlap(padded, t);
        if (cost < best_cost) {
          best_cost = cost;
          best = b;
          best_ring = ring;
          if (cost == 0) break;
        }
      }
    }
    if (!std::isfinite(best_cost)) best = {l.x, l.y, l.x + w, l.y + h};  // nowhere inside: beside the point
    l.left = best.left;
    l.bottom = best.bottom;
    l.right = best.right;
    l.top = best.top;
    l.leader = best_ring > 0;
    taken.push_back(best);
  }
  return labels;
}

}  // namespace rastray::cli
