// `rastray bench --accel-sweep`: every rung of both acceleration ladders timed on the same scenes -- UV spheres
// of 1e2..1e6 triangles, the built-in scene, a real mesh when one is installed, and the two classic failures
// (a uniform grid on a teapot in a stadium, an object-median BVH on very unequal triangles) -- with build
// time, memory and the work per pixel from the cost maps; tables, CSV and a log-log plot of time and tests
// per pixel against triangles with each rung's fitted slope.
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

struct AccelSweepOptions {
  SuiteOptions suite;
  int side = 256;  // image side for every scene
  std::vector<size_t> triangle_counts = {100, 316, 1000, 3162, 10000, 100000, 1000000};
  // Rungs that test every primitive at every pixel (none, sphere, box on one object; the screen rasterizer)
  // are skipped where triangles x pixels is above this (a few seconds a run).
  double every_pixel_budget = 3e8;
};

struct AccelPoint {
  std::string scene;  // "sphere:1000", "default scene", "stadium:100000", ...
  std::string rung;  // "accel:grid", "raster:tiles", ...
  size_t triangles = 0;
  std::optional<double> frame_s;  // the whole frame (the raycaster's includes its build), median
  double build_s = 0;  // the structure alone (raycaster rungs)
  size_t memory_bytes = 0;
  double tests_per_pixel = 0;  // primary primitive tests (raycaster) or edge tests (rasterizer), mean
  double nodes_per_pixel = 0;  // primary node / cell / bound visits (raycaster)
  double shadow_per_pixel = 0;  // shadow rays' primitive tests (raycaster)
  std::string skipped;
};

struct AccelSweep {
  int side = 256;
  std::vector<AccelPoint> points;
  std::vector<std::string> notes;
  std::string plot;
};

AccelSweep run_accel_sweep(const AccelSweepOptions& options);
// accel_sweep.{dat,gp,csv} and (with gnuplot) accel_sweep.png into the bench's result set.
void add_accel_sweep_files(OutputSet& set, const std::filesystem::path& dir, AccelSweep& s);
void print_accel_sweep(std::ostream& out, const AccelSweep& s);
nlohmann::json accel_sweep_json(const AccelSweep& s);
// The least-squares slope of log y against log x over every measured sphere point of `rung`, `y` one of
// "frame_s" or "tests_per_pixel"; nullopt with fewer than two points.
std::optional<double> fitted_slope(const AccelSweep& s, const std::string& rung, const std::string& y);

}  // namespace rastray::bench
