// `rastray bench --scaling`: generated spheres of 1e2..1e6 triangles at one size, and one sphere at
// 256^2..2048^2 pixels, timed for the four loops and both peers; written as data and a log-log plot
// (gnuplot, pngcairo) where the O(T P) of the naive loops, the O(T + P) of the rasterizer and the
// O(P log T) of the BVH show as slopes.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/bench/suite.h"
#include "common/util/output_set.h"

namespace rastray::bench {

struct ScalingOptions {
  SuiteOptions suite;
  std::vector<size_t> triangle_counts = {100, 316, 1000, 3162, 10000, 31623, 100000, 316228, 1000000};
  // The sweeps are sized so that the naive loops have a few points each under the budget: the triangle
  // sweep at 256^2, the pixel sweep on a sphere of 100 triangles.
  int triangles_side = 256;  // the image side of the triangle sweep
  std::vector<int> sides = {256, 362, 512, 724, 1024, 1448, 2048};
  size_t pixels_triangles = 100;  // the mesh of the pixel sweep
  double naive_budget = 7e7;  // naive loops: points with triangles x pixels above this are skipped (~3 s)
};

// One measured (or skipped) point of one series.
struct ScalingPoint {
  std::string sweep;  // "triangles" or "pixels"
  std::string series;  // raster, raytrace, raster-naive, raytrace-naive, gl, embree, raytrace-visibility
  size_t triangles = 0;
  size_t pixels = 0;
  std::optional<double> seconds;  // median; empty when skipped
  std::string skipped;  // why
};

struct Scaling {
  std::vector<ScalingPoint> points;
  std::vector<std::string> notes;
  std::string plot;  // the PNG written, empty when gnuplot was not found
};

Scaling run_scaling(const ScalingOptions& options);
// scaling.dat, scaling.gp, scaling.csv and (with gnuplot) scaling.png of `dir`, into the bench's result set.
void add_scaling_files(OutputSet& set, const std::filesystem::path& dir, const ScalingOptions& options, Scaling& s);
void print_scaling(std::ostream& out, const Scaling& s);
nlohmann::json scaling_json(const Scaling& s);

}  // namespace rastray::bench
