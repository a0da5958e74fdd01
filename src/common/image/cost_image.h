// The cost maps as pictures: work per pixel on a sequential, perceptually uniform colour map (viridis) over a
// log scale, with a labelled colour bar, and their figures for summary.json.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <span>
#include <vector>

#include "common/image/cost_map.h"
#include "common/image/image8.h"

namespace rastray {

// Matplotlib's viridis (van der Walt and Smith, 2015) at t in [0, 1], from nine of its samples.
glm::u8vec3 viridis(double t);
// Position of a count on the log map: log(1 + v) / log(1 + max), 0 when max is 0.
double cost_position(double v, double max);

// Per pixel, every counted kind of work added up (primitive tests and node visits, or edge and depth tests).
std::vector<uint32_t> total_cost(const CostMap& cost);
// What total_cost adds, in words, for the colour bar ("primitive tests + node visits (primary and shadow)").
std::string total_cost_words(const CostMap& cost);

// The map of `total` (width x height) with a colour bar at its right: ticks at 1, 10, 100 ... and `max`
// (the scale, shared by the two sides of a compare so their colours mean the same), and the title lines.
Image8 cost_image(const std::vector<uint32_t>& total, int width, int height, uint32_t max,
                  const std::vector<std::string>& title);

// The figures of one kind over the pixels: mean, 99th percentile, max and total.
struct CostFigures {
  double mean = 0;
  uint32_t p99 = 0, max = 0;
  uint64_t total = 0;
};
CostFigures cost_figures(std::span<const uint32_t> counts);

}  // namespace rastray
