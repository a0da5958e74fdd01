// Options every renderer understands. Defaults give the robust, agreeing configuration.
#pragma once
#include <string>
#include <string_view>
#include <utility>

#include "common/geometry/ray_triangle.h"
#include "common/scene/texture.h"
#include "common/util/memory_budget.h"

namespace rastray {

// The fast rasterizer's edge functions: exact antisymmetric double (robust default), plain float, or the
// screen vertices snapped to a 1/16 or 1/256 pixel grid and evaluated exactly in integers.
enum class EdgeFunctions { Double, Float, Fixed4, Fixed8 };
// What the fast rasterizer's depth test compares: the interpolated eye depth in double (default), or window
// depth stored as float z, reversed float z (near 1, far 0) or a 24-bit integer.
enum class DepthFormat { EyeDouble, Float, ReversedFloat, Int24 };
// Where the raycaster's shadow rays start: off the surface by the hit point's rounding-error bound, from
// t = 0 (default), or at t = shadow_epsilon from the point itself (the classic tolerance, to experiment with).
enum class ShadowOffset { Bound, Epsilon };
// The raycaster's acceleration ladder (raytrace/accel/): every primitive; a bounding sphere or box per object
// first; a uniform grid; an SAH kd-tree; a BVH split at the object median; the binned-SAH BVH (default).
enum class AccelStructure { None, Sphere, Box, Grid, KdTree, BvhMedian, Bvh };
// The fast rasterizer's pixel traversal: every pixel of the screen, the triangle's bounding box, tiles with
// whole-tile rejection (default), or coarse-to-fine blocks.
enum class RasterTraversal { Screen, BBox, Tiles, Hierarchical };

// The names the command line, the viewer and summary.json use for the two ladders.
inline constexpr std::pair<AccelStructure, std::string_view> kAccelNames[] = {
    {AccelStructure::None, "none"},       {AccelStructure::Sphere, "sphere"},
    {AccelStructure::Box, "box"},         {AccelStructure::Grid, "grid"},
    {AccelStructure::KdTree, "kdtree"},   {AccelStructure::BvhMedian, "bvh-median"},
    {AccelStructure::Bvh, "bvh"}};
inline constexpr std::pair<RasterTraversal, std::string_view> kRasterTraversalNames[] = {
    {RasterTraversal::Screen, "screen"},
    {RasterTraversal::BBox, "bbox"},
    {RasterTraversal::Tiles, "tiles"},
    {RasterTraversal::Hierarchical, "hierarchical"}};
// The torus's root finders and the bounding volume first (geometry/root_finding.h).
inline constexpr std::pair<geometry::RootFinder, std::string_view> kRootFinderNames[] = {
    {geometry::RootFinder::Isolate, "isolate"},
    {geometry::RootFinder::ClosedForm, "closed-form"},
    {geometry::RootFinder::Sturm, "sturm"},
    {geometry::RootFinder::Newton, "newton"},
    {geometry::RootFinder::March, "march"}};
inline constexpr std::pair<geometry::RootBound, std::string_view> kRootBoundNames[] = {
    {geometry::RootBound::None, "none"}, {geometry::RootBound::Sphere, "sphere"}, {geometry::RootBound::Box, "box"}};
template <class E, size_t N>
constexpr std::string_view name_of(E value, const std::pair<E, std::string_view> (&names)[N]) {
  for (const auto& [e, n] : names)
    if (e == value) return n;
  return "?";
}

struct RenderOptions {
  int threads = 0;  // 0: all cores
  // Shadows: the raycaster starts shadow rays off the surface by the hit's error bound, or (Epsilon) at
  // t = shadow_epsilon (scaled by the hit's magnitude when shadow_epsilon_scaled); the rasterizer's shadow
  // map compares with shadow_bias.
  ShadowOffset shadow_offset = ShadowOffset::Bound;
  double shadow_epsilon = 1e-4;
  bool shadow_epsilon_scaled = true;
  double shadow_bias = 2e-3;  // relative to the light-space depth
  // The rasterizer's lookup point is pushed off the surface by this many shadow-map texels along the normal
  // ("normal offset"); 0 with bias 0 shows the shadow map's own acne.
  double shadow_normal_offset = 1.5;
  int shadow_map_size = 0;  // per cube face side; 0: the frame's larger side, clamped to 256..2048
  int sphere_segments = 0;  // rasterizer's sphere tessellation; 0: chosen from screen size
  int tessellation = 0;  // segments around every analytic shape (and sphere, unless sphere_segments); 0: auto
  geometry::RootFinding roots{};  // the raycaster's root finder for the torus, and the bound it clips to first
  RayTriangleMethod ray_triangle = RayTriangleMethod::Watertight;
  Precision precision = Precision::Double;
  TextureFilter texture_filter = TextureFilter::Bilinear;
  // The fast rasterizer's pixel loop (its shadow maps keep the defaults).
  EdgeFunctions edge_functions = EdgeFunctions::Double;
  bool top_left_rule = true;  // off: a pixel centre exactly on an edge counts for both triangles
  bool perspective_correct = true;  // off: affine (screen-space) barycentrics for uv and normals; depth stays correct
  DepthFormat depth_format = DepthFormat::EyeDouble;
  AccelStructure accel = AccelStructure::Bvh;  // the raycaster's (raytrace); the naive loops ignore it
  RasterTraversal raster_traversal = RasterTraversal::Tiles;  // the fast rasterizer's camera pass
  bool cost_map = false;  // record per pixel the work spent there (FrameBuffer::cost)
  int samples_per_pixel = 1;  // 1, 4, 16, 64: an s x s grid; colour is the mean, depth and ids the centre's
  bool progress = false;  // report progress on stderr
  // The run's memory budget (common/util/memory_budget.h): the tessellations, the shadow maps, the frame buffers
  // and the acceleration structures are estimated against it before they are allocated. Default: no budget.
  MemoryBudget memory{};

  bool operator==(const RenderOptions&) const = default;
};

}  // namespace rastray
