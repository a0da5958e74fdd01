#include "cli/accuracy/pareto.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rastray::cli {

namespace {
double error_of(const PlotPoint& p, bool colour) { return colour ? p.colour_error : p.geometry_error; }
bool overlap(const PlotPoint& a, const PlotPoint& b) { return a.lo() <= b.hi() && b.lo() <= a.hi(); }
// Errors within 0.1 % of each other are the same error (float variants differ from the exact ones by a few 1e-6
// in their colour error: nothing anyone sees).
bool same_error(double a, double b) { return std::fabs(a - b) <= kSameError * std::max(std::fabs(a), std::fabs(b)); }
}  // namespace

bool dominates(const PlotPoint& j, const PlotPoint& i, bool colour) {
  const double ej = error_of(j, colour), ei = error_of(i, colour);
  if (!same_error(ej, ei)) return ej < ei && j.lo() <= i.hi();  // better, and not measurably slower
  if (j.hi() < i.lo()) return true;  // as good, measurably faster
  return overlap(j, i) && j.time_ms < i.time_ms;  // as good, as fast within noise: the lower median stays
}

std::vector<size_t> pareto_front(const std::vector<PlotPoint>& points, bool colour) {
  // Of two points with the same error and the same median, neither dominates: the first one stays.
  auto puts_off = [&](size_t j, size_t i) {
    return dominates(points[j], points[i], colour) ||
           (j < i && same_error(error_of(points[j], colour), error_of(points[i], colour)) &&
            points[j].time_ms == points[i].time_ms);
  };
  std::vector<size_t> front;
  for (size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < points.size() && !dominated; ++j) dominated = j != i && puts_off(j, i);
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) { return points[a].time_ms < points[b].time_ms; });
  return front;
}

std::vector<size_t> within_noise_of(const std::vector<PlotPoint>& points, bool colour) {
  const std::vector<size_t> front = pareto_front(points, colour);
  std::vector<size_t> neighbour(points.size(), SIZE_MAX);
  for (size_t i = 0; i < points.size(); ++i) {
    if (std::find(front.begin(), front.end(), i) != front.end()) continue;
    for (size_t j : front)  // the front's point of lowest error among those as fast as i within noise
      if (overlap(points[j], points[i]) && dominates(points[j], points[i], colour) &&
          (neighbour[i] == SIZE_MAX || error_of(points[j], colour) < error_of(points[neighbour[i]], colour)))
        neighbour[i] = j;
  }
  return neighbour;
}

}  // namespace rastray::cli
