// A uniform grid (Fujimoto et al. 1986; Amanatides and Woo, "A Fast Voxel Traversal Algorithm", 1987): the
// scene's box cut into equal cells, each listing the primitives whose box overlaps it; a ray walks the cells
// it passes through in order (3D-DDA) and stops once the closest hit is before the next cell.
//
//   resolution  the usual heuristic: about kCellsPerPrimitive cells per primitive, cells as cubic as the box
//               allows (n_a = extent_a * cbrt(k N / volume)), at most kMaxSide per axis;
//   binning     a primitive goes into every cell its box overlaps, the box padded by 1e-5 of a cell so that
//               the walk's rounding near cell corners never skips a cell a hit is in;
//   walk        the next boundary on each axis recomputed from the cell index (no accumulated steps); a
//               test that can hit beyond a triangle's box by `growth` (box_slack: the float and non-watertight
//               tests) walks a thick ray, every cell within that distance of the thin one (every cell of
//               the grid when that is more than kMaxThickness cells: far from the origin in float);
//   repeats     a primitive in several cells is tested once per ray when a small cache of the last ids sees
//               it; a repeat the cache misses is tested again (same answer: closer() is order-independent).
//
// Its classic failure: the teapot in a stadium -- one small dense mesh in a large empty scene puts the mesh
// in a handful of cells, each listing hundreds of triangles.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "raytrace/accel/accelerator.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

class UniformGrid : public Accelerator {
 public:
  static constexpr double kCellsPerPrimitive = 4;
  static constexpr int kMaxSide = 512;
  static constexpr double kMaxThickness = 2;  // cells; a thicker ray visits every cell
  explicit UniformGrid(const Scene& scene);

  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const override;
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const override;
  size_t memory_bytes() const override;
  std::string describe() const override;

  const Bounds& bounds() const { return bounds_; }
  glm::ivec3 resolution() const { return n_; }
  // The primitives listed in cell (x, y, z).
  size_t cell_count(glm::ivec3 c) const { return cell_begin_[index(c) + 1] - cell_begin_[index(c)]; }
  // The cell's box, in world space.
  Bounds cell_bounds(glm::ivec3 c) const;

 private:
  size_t index(glm::ivec3 c) const { return (size_t(c.z) * n_.y + c.y) * n_.x + c.x; }
  // Calls visit(cell index, t_exit) for each cell the ray passes through from t_min on, in order, until it
  // returns true (stop) or the walk passes t_limit() (a callable: the closest hit so far, or t_max).
  template <class Visit, class Limit>
  void walk(const geometry::Ray& ray, double t_min, double t_max, double growth, Visit visit, Limit t_limit) const;

  const Scene& scene_;
  Bounds bounds_;
  glm::ivec3 n_{1};
  glm::dvec3 lo_{0}, cell_{1};  // the grid's corner and cell size, in double
  std::vector<uint32_t> cell_begin_;  // cell i lists prims_[cell_begin_[i] .. cell_begin_[i + 1])
  std::vector<uint32_t> prims_;
};

}  // namespace rastray::raytrace
