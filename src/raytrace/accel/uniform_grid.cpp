#include "raytrace/accel/uniform_grid.h"

#include "raytrace/accel/recent_prims.h"

#include <algorithm>
#include <cmath>

#include "raytrace/all_primitives.h"
#include "raytrace/box_test.h"

namespace rastray::raytrace {

namespace {

constexpr double kBinPad = 1e-5;  // of a cell: the binning's margin for the walk's rounding

// x rounded down into [lo, hi], clamped in double before the conversion: a point rounded far outside a thin
// grid gives an x beyond any int (undefined as an int), and a NaN (a box reaching infinity) gives lo.
int clamped(double x, int lo, int hi) { return x >= hi ? hi : x > lo ? int(x) : lo; }
// The cell (0 .. n-1) that offset x (in cells from the grid's corner) falls in.
int cell_of(double x, int n) { return clamped(x, 0, n - 1); }

}  // namespace

UniformGrid::UniformGrid(const Scene& scene) : scene_(scene) {
  const uint32_t n = uint32_t(scene.primitive_count());
  std::vector<Bounds> boxes(n);
  for (uint32_t p = 0; p < n; ++p) bounds_.grow(boxes[p] = primitive_bounds(scene, p));
  if (n == 0) bounds_ = Bounds{glm::vec3(0), glm::vec3(0)};
  // Resolution: cells about as cubic as the box allows, kCellsPerPrimitive of them per primitive. A flat
  // axis (extent below 1e-3 of the largest) does not shrink the volume to nothing.
  const glm::dvec3 extent = glm::dvec3(bounds_.hi) - glm::dvec3(bounds_.lo);
  const double largest = std::max({extent.x, extent.y, extent.z});
  const glm::dvec3 sides = glm::max(extent, glm::dvec3(largest * 1e-3));
  // A box reaching infinity (a primitive box beyond float range) gets one cell. Float extents keep the volume
  // within double's range: at least (1.4e-48)^3, at most (6.8e38)^3.
  const double per_unit =
      largest > 0 && std::isfinite(largest) ? std::cbrt(kCellsPerPrimitive * n / (sides.x * sides.y * sides.z)) : 0;
  for (int a = 0; a < 3; ++a)
    n_[a] = extent[a] > largest * 1e-3 ? clamped(std::ceil(extent[a] * per_unit), 1, kMaxSide) : 1;
  lo_ = glm::dvec3(bounds_.lo);
  cell_ = glm::max(extent / glm::dvec3(n_), glm::dvec3(1e-300));
  // Binning in two passes (count, then fill) into one array.
  auto cell_range = [&](const Bounds& b, glm::ivec3& c0, glm::ivec3& c1) {
    for (int a = 0; a < 3; ++a) {
      const double pad = kBinPad * cell_[a];
      c0[a] = cell_of((double(b.lo[a]) - pad - lo_[a]) / cell_[a], n_[a]);
      c1[a] = cell_of((double(b.hi[a]) + pad - lo_[a]) / cell_[a], n_[a]);
    }
  };
  const size_t cells = size_t(n_.x) * n_.y * n_.z;
  cell_begin_.assign(cells + 1, 0);
  auto for_each_cell = [&](const Bounds& b, auto f) {
    glm::ivec3 c0, c1;
    cell_range(b, c0, c1);
    for (int z = c0.z; z <= c1.z; ++z)
      for (int y = c0.y; y <= c1.y; ++y)
        for (int x = c0.x; x <= c1.x; ++x) f(index({x, y, z}));
  };
  for (uint32_t p = 0; p < n; ++p) for_each_cell(boxes[p], [&](size_t i) { ++cell_begin_[i + 1]; });
  for (size_t i = 0; i < cells; ++i) cell_begin_[i + 1] += cell_begin_[i];
  prims_.resize(cell_begin_[cells]);
  std::vector<uint32_t> next(cell_begin_.begin(), cell_begin_.end() - 1);
  for (uint32_t p = 0; p < n; ++p) for_each_cell(boxes[p], [&](size_t i) { prims_[next[i]++] = p; });
}

size_t UniformGrid::memory_bytes() const { return (cell_begin_.size() + prims_.size()) * sizeof(uint32_t); }

std::string UniformGrid::describe() const {
  return std::to_string(n_.x) + " x " + std::to_string(n_.y) + " x " + std::to_string(n_.z) + " cells, " +
         std::to_string(prims_.size()) + " references";
}

Bounds UniformGrid::cell_bounds(glm::ivec3 c) const {
  Bounds b;
  b.lo = glm::vec3(lo_ + glm::dvec3(c) * cell_);
  b.hi = glm::vec3(lo_ + glm::dvec3(c + 1) * cell_);
  return b;
}

template <class Visit, class Limit>
void UniformGrid::walk(const geometry::Ray& ray, double t_min, double t_max, double growth, Visit visit,
                       Limit t_limit) const {
  const glm::dvec3 inv_dir = 1.0 / ray.dir;
  // Enter the grid's box (grown by the test's slack and the binning pad) by the conservative slab test.
  const double pad = growth + kBinPad * std::min({cell_.x, cell_.y, cell_.z});
  const double t_enter = ray_box_entry(ray.origin, inv_dir, bounds_, t_min, t_max, pad);
  if (!(t_enter < std::numeric_limits<double>::infinity())) return;
  // The cell of the entry point, clamped into the grid (rounding may put the point just outside).
  const glm::dvec3 p = ray.origin + t_enter * ray.dir;
  glm::ivec3 c, step;
  for (int a = 0; a < 3; ++a) {
    c[a] = cell_of((p[a] - lo_[a]) / cell_[a], n_[a]);
    step[a] = ray.dir[a] > 0 ? 1 : ray.dir[a] < 0 ? -1 : 0;
  }
  // The rounding of p (and of the cells' exit distances), generously 8 ulps of the ray's reach: the binning pad
  // covers it in any ordinary grid, but a grid far smaller than that reach (cells of 1e-39 seen from 1e-8,
  // found by fuzz_bvh_build) cannot be walked cell by cell, so the ray is thickened by it.
  const double min_cell = std::min({cell_.x, cell_.y, cell_.z});
  const double reach = std::max({std::abs(ray.origin.x), std::abs(ray.origin.y), std::abs(ray.origin.z)}) +
                       t_enter * std::max({std::abs(ray.dir.x), std::abs(ray.dir.y), std::abs(ray.dir.z)});
  if (reach * 0x1p-50 > kBinPad * min_cell) growth += reach * 0x1p-50;
  // A thick ray: every cell within `growth` of the thin ray's cell (r cells on each side). Thicker than a few
  // cells, the walk would visit the grid many times over: then every cell once, in index order (also when the
  // thickness is not a number: an infinite growth over infinite cells, beyond the loaders' extent).
  const double r_cells = growth > 0 ? std::ceil(growth / min_cell) : 0;
  if (!(r_cells <= kMaxThickness)) {
    for (size_t i = 0; i + 1 < cell_begin_.size(); ++i)
      if (visit(i, t_enter)) return;
    return;
  }
  const int r = int(r_cells);
  // Where the ray leaves cell c on axis a: its far boundary, recomputed from the index.
  auto exit_on = [&](int a) {
    if (step[a] == 0) return std::numeric_limits<double>::infinity();
    const double boundary = lo_[a] + double(c[a] + (step[a] > 0)) * cell_[a];
    return (boundary - ray.origin[a]) * inv_dir[a];
  };
  while (true) {
    const double tx = exit_on(0), ty = exit_on(1), tz = exit_on(2);
    const double t_exit = std::min({tx, ty, tz});
    bool stop = false;
    for (int dz = -r; dz <= r && !stop; ++dz)
      for (int dy = -r; dy <= r && !stop; ++dy)
        for (int dx = -r; dx <= r && !stop; ++dx) {
          glm::ivec3 k = c + glm::ivec3(dx, dy, dz);
          if (glm::any(glm::lessThan(k, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(k, n_))) continue;
          stop = visit(index(k), t_exit);
        }
    if (stop || !(t_exit <= t_limit()) || std::isinf(t_exit)) return;  // NaN or a zero direction: stop
    const int a = tx == t_exit ? 0 : ty == t_exit ? 1 : 2;
    c[a] += step[a];
    if (c[a] < 0 || c[a] >= n_[a]) return;
  }
}

std::optional<PrimitiveHit> UniformGrid::closest(const geometry::Ray& ray, double t_min, double t_max,
                                                 const geometry::RayTriangleTest& test, Counters& counters) const {
  const BoxSlack slack = box_slack(test);
  const AllPrimitives all{scene_};
  std::optional<PrimitiveHit> best;
  RecentPrims recent;
  // The walk ends once the next cell starts after the closest hit (widened as the BVH widens its boxes).
  auto limit = [&] { return best ? best->t * slack.t_scale : t_max; };
  auto visit = [&](size_t cell, double) {
    ++counters.bvh_nodes_visited;
    for (uint32_t i = cell_begin_[cell]; i < cell_begin_[cell + 1]; ++i)
      if (!recent.seen(prims_[i])) all.test_one(prims_[i], ray, t_min, t_max, test, best, counters);
    return false;
  };
  walk(ray, t_min, t_max, box_growth(slack, ray.origin, bounds_), visit, limit);
  return best;
}

bool UniformGrid::occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                           Counters& counters) const {
  const BoxSlack slack = box_slack(test);
  RecentPrims recent;
  bool hit = false;
  auto visit = [&](size_t cell, double) {
    ++counters.bvh_nodes_visited;
    for (uint32_t i = cell_begin_[cell]; i < cell_begin_[cell + 1]; ++i) {
      if (recent.seen(prims_[i])) continue;
      ++counters.intersection_tests;
      if (occludes(scene_, test, prims_[i], ray, t_min, t_max)) return hit = true;
    }
    return false;
  };
  walk(ray, t_min, t_max, box_growth(slack, ray.origin, bounds_), visit, [&] { return t_max; });
  return hit;
}

}  // namespace rastray::raytrace
