// Ray-triangle intersection in three methods, each in float or double:
//   planar      the lecture's: hit the supporting plane, then barycentrics in the plane's coordinates;
//   moller      Möller & Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 1997;
//   watertight  Woop, Benthin & Wald, "Watertight Ray/Triangle Intersection", JCGT 2013.
// Every renderer calls these; there is no second copy of ray-triangle anywhere.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/ray.h"
#include "common/geometry/root_finding.h"
namespace rastray {
// The three methods and two precisions (the geometry owns them; RenderOptions names them).
enum class RayTriangleMethod { Watertight, MollerTrumbore, Planar };
enum class Precision { Float, Double };
}  // namespace rastray

namespace rastray::geometry {

// t along the ray, and barycentrics b1, b2 of vertices p1, p2 (p0's is 1 - b1 - b2).
struct TriangleHit {
  double t = 0;
  double b1 = 0, b2 = 0;
};

template <class Real>
std::optional<TriangleHit> ray_triangle_planar(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                               const glm::dvec3& p2, double t_min, double t_max);
template <class Real>
std::optional<TriangleHit> ray_triangle_moller(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                               const glm::dvec3& p2, double t_min, double t_max);
// Watertight: never misses a ray through a shared edge or vertex. With tie_rule, an edge value of
// exactly zero counts only on a "top-left" edge in ray space, so such a ray hits exactly one triangle.
template <class Real>
std::optional<TriangleHit> ray_triangle_watertight(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                                   const glm::dvec3& p2, double t_min, double t_max,
                                                   bool tie_rule = true);

// The double watertight test's edge values are within kShearedEdgeBound * (Mx_q My_r + My_q Mx_r) of the exact
// ones, M a sheared coordinate's magnitude before cancellation (|x| + |s z|): the vertex relative to the origin,
// the shear and the 2x2 product each round (about 8 roundings deep; 32 leaves headroom). Within it, the
// test takes the exact side of the edge (ray_exact.h): the rasterizer decides the same edges the same way.
inline constexpr double kShearedEdgeBound = 32 * 0x1p-53;

// The method and precision chosen at run time (RenderOptions::ray_triangle / precision).
struct RayTriangleTest {
  RayTriangleMethod method = RayTriangleMethod::Watertight;
  Precision precision = Precision::Double;
  RootFinding roots{};  // the analytic surfaces' root finder (the torus's quartic); triangles ignore it

  std::optional<TriangleHit> operator()(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                        const glm::dvec3& p2, double t_min, double t_max) const;
  // Does this test decide near-ties exactly (edges, and the order of hits within kDepthTieRelative)? Only the
  // double watertight test: its t is within ~1e-15 of the exact one, so ordering the close ones exactly keeps
  // "closer" a consistent order. A float or Moller-Trumbore t can be off by more than the window, and mixing
  // exact and rounded comparisons could then make the winner depend on the order of the tests.
  bool exact_ties() const { return method == RayTriangleMethod::Watertight && precision == Precision::Double; }
};

}  // namespace rastray::geometry
