// The raycaster's acceleration structures built on arbitrary float triangle soups (issue 30): the fuzz bytes
// choose up to 64 triangles and 3 spheres whose coordinates are the soup's scale (a denormal, 1e-38, 1e-30,
// 1, 1e18, 3e38, ...) times small fractions, or specials -- any 32-bit pattern (NaN and infinities among them),
// +-0, denormals, the floats next to FLT_MAX, a coordinate already used or one ulp from it. Every builder runs
// on the soup: the binary BVH (SAH and object median), its 8-wide collapse, the kd-tree, the uniform grid and
// the object bounds. Then up to 6 rays, aimed at vertices and centres of the soup's triangles, go through
// every rung of the ladder and the packet traversal, in three ray-triangle variants.
//
// Checked besides "no crash, no sanitizer report, no hang":
//   - the binary trees hold every primitive exactly once, leaves of 1..4, depth <= kBvhMaxDepth, each box
//     holding its children's boxes and its primitives' boxes; the wide tree's leaves hold every primitive once;
//   - where the loaders would accept the soup (every coordinate within +-1e18: within_scene_extent, which every
//     loader applies, so NaN and infinities are refused there), every rung's closest hit is the brute-force
//     loop's bit for bit (primitive, t, barycentrics) and its shadow query the same answer; beyond that, only
//     that nothing crashes, and only in the float variants (the double test's exact tie rule on coordinates
//     spread from 2^-149 to 2^128 takes a second an input under the sanitizers).
#include <fuzzer/FuzzedDataProvider.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/scene_builder.h"
#include "common/scene/scene_extent.h"
#include "fuzz_support.h"
#include "raytrace/accel/accelerator.h"
#include "raytrace/accel/kd_tree.h"
#include "raytrace/accel/uniform_grid.h"
#include "raytrace/all_primitives.h"
#include "raytrace/bvh.h"
#include "raytrace/wide_bvh.h"

namespace {
using namespace rastray;
using fuzz::invariant_failed;

float from_bits(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// The soup's scale: where its coordinates live.
float soup_scale(FuzzedDataProvider& in) {
  static const float kScales[] = {1.0f,  FLT_TRUE_MIN, 1e-40f, 1e-38f, 1e-36f, 1e-30f, 1e-20f,
                                  1e-6f, 1e6f,         1e18f,  1e30f,  3e38f,  FLT_MAX};
  const uint8_t k = in.ConsumeIntegral<uint8_t>();
  if (k < 2 * std::size(kScales)) return kScales[k % std::size(kScales)];
  const float raw = std::fabs(from_bits(in.ConsumeIntegral<uint32_t>()));
  return std::isfinite(raw) && raw > 0 ? raw : 1.0f;
}

// One coordinate: mostly the scale times a small fraction (ordinary geometry at that scale), else a special.
float coordinate(FuzzedDataProvider& in, float scale, const std::vector<float>& earlier) {
  const uint32_t sign = in.ConsumeBool() ? 0x80000000u : 0;
  switch (in.ConsumeIntegralInRange(0, 15)) {
    case 0:
      return from_bits(in.ConsumeIntegral<uint32_t>());  // any pattern: NaN, +-inf, denormals
    case 1:
      return from_bits(sign);  // +0 or -0
    case 2:
      return from_bits(sign | in.ConsumeIntegralInRange<uint32_t>(1, 0x7FFFFF));  // a denormal
    case 3:
      return from_bits(sign | (0x7F7FFFFFu - in.ConsumeIntegralInRange<uint32_t>(0, 255)));  // near FLT_MAX
    case 4:
    case 5:
      if (!earlier.empty()) return earlier[in.ConsumeIntegralInRange<size_t>(0, earlier.size() - 1)];
      return 0.0f;
    case 6:
      if (!earlier.empty()) {
        const float e = earlier[in.ConsumeIntegralInRange<size_t>(0, earlier.size() - 1)];
        return std::nextafter(e, in.ConsumeBool() ? INFINITY : -INFINITY);
      }
      return scale;
    default:
      return scale * float(in.ConsumeIntegralInRange(-16, 16)) / float(in.ConsumeIntegralInRange(1, 4));
  }
}

struct Soup {
  Scene scene;
  bool loadable = true;  // every coordinate within the loaders' extent (finite, within +-1e18)
};

// A soup of triangles (through append_mesh, which drops the exactly degenerate ones as the loaders do, or
// straight into the scene, zero-area ones included) and spheres.
Soup make_soup(FuzzedDataProvider& in) {
  Soup s;
  Scene& scene = s.scene;
  scene.materials.push_back(Material{});
  const float scale = soup_scale(in);
  std::vector<float> used;
  auto point = [&] {
    glm::vec3 p;
    for (int a = 0; a < 3; ++a) used.push_back(p[a] = coordinate(in, scale, used));
    s.loadable = s.loadable && within_scene_extent(glm::dvec3(p));
    return p;
  };
  const int triangles = in.ConsumeIntegralInRange(0, 64);
  const bool through_loader_rule = in.ConsumeBool();
  MeshData mesh;
  for (int t = 0; t < triangles; ++t) {
    const uint32_t base = uint32_t(mesh.positions.size());
    for (int k = 0; k < 3; ++k) mesh.positions.push_back(glm::dvec3(point()));
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  if (through_loader_rule) {
    append_mesh(scene, mesh, glm::dmat4(1.0), 0);
  } else {
    for (const glm::dvec3& p : mesh.positions) scene.positions.push_back(glm::vec3(p));
    for (const glm::uvec3& t : mesh.triangles) scene.triangles.push_back(Triangle{{t.x, t.y, t.z}, 0});
  }
  const int spheres = in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < spheres; ++i) {
    Sphere sphere{point(), std::fabs(coordinate(in, scale, used)), 0};
    if (!(sphere.radius > 0)) sphere.radius = scale;
    s.loadable = s.loadable && within_scene_extent(double(sphere.radius));
    scene.spheres.push_back(sphere);
  }
  return s;
}

// Does outer hold inner? False when either has a NaN: no node box may have one (make_ref makes NaN bounds infinite).
bool contains(const raytrace::Bounds& outer, const raytrace::Bounds& inner) {
  return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) && glm::all(glm::greaterThanEqual(outer.hi, inner.hi));
}

// The binary tree's invariants: every primitive once, leaves of 1..4, bounded depth, boxes nested.
void check_binary_tree(const Scene& scene, raytrace::BvhSplit split) {
  using namespace raytrace;
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> prims;
  const int depth = build_bvh(scene, 1, nodes, prims, split);
  const std::string name = split == BvhSplit::Sah ? "bvh" : "bvh-median";
  if (depth > kBvhMaxDepth) invariant_failed(name + ": depth " + std::to_string(depth) + " > kBvhMaxDepth");
  if (prims.size() != scene.primitive_count()) invariant_failed(name + ": primitive count");
  std::vector<int> seen(prims.size(), 0);
  for (uint32_t p : prims)
    if (p >= seen.size() || seen[p]++) invariant_failed(name + ": a primitive missing or listed twice");
  if (prims.empty()) return;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const BvhNode& n = nodes[i];
    if (n.count > 0) {
      if (n.count > 4 || n.first + n.count > prims.size()) invariant_failed(name + ": leaf range");
      for (uint32_t k = n.first; k < n.first + n.count; ++k)
        if (!contains(n.bounds, primitive_bounds(scene, prims[k])))
          invariant_failed(name + ": a leaf box misses its primitive");
    } else {
      if (n.first <= i + 1 || n.first >= nodes.size()) invariant_failed(name + ": child index");
      if (!contains(n.bounds, nodes[i + 1].bounds) || !contains(n.bounds, nodes[n.first].bounds))
        invariant_failed(name + ": a child box outside its parent's");
    }
  }
  if (WideBvh::supported()) {
    WideBvh wide(scene, nodes, prims, 1);
    std::vector<int> in_leaf(prims.size(), 0);
    for (const WideBvh::Leaf& leaf : wide.leaves())
      for (int k = 0; k < leaf.count; ++k)
        if (leaf.prim[k] >= in_leaf.size() || in_leaf[leaf.prim[k]]++)
          invariant_failed(name + ": the wide tree misses or repeats a primitive");
  }
}

bool same_hit(const std::optional<PrimitiveHit>& a, const std::optional<PrimitiveHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->prim == b->prim && std::memcmp(&a->t, &b->t, 8) == 0 && std::memcmp(&a->b1, &b->b1, 8) == 0 &&
                std::memcmp(&a->b2, &b->b2, 8) == 0);
}

// At most this many rays an input: one packet.
constexpr int kMaxRays = 6;
static_assert(kMaxRays <= raytrace::RayPacket::kSize);

// A query: the ray, its range.
struct Query {
  geometry::Ray ray;
  double t_min = 0, t_max = std::numeric_limits<double>::infinity();
};

// Rays aimed at a vertex or a triangle's centre from a point of the soup's box or from the bytes.
std::vector<Query> make_queries(FuzzedDataProvider& in, const Scene& scene, bool& loadable) {
  std::vector<Query> out;
  const int n = scene.triangles.empty() ? 0 : in.ConsumeIntegralInRange(1, kMaxRays);
  std::vector<float> used;
  for (int i = 0; i < n; ++i) {
    const Triangle& t = scene.triangles[in.ConsumeIntegralInRange<size_t>(0, scene.triangles.size() - 1)];
    glm::dvec3 target(0);
    if (in.ConsumeBool()) {
      target = glm::dvec3(scene.positions[t.v[in.ConsumeIntegralInRange(0, 2)]]);  // a vertex: the tie rule
    } else {
      for (uint32_t v : t.v) target += glm::dvec3(scene.positions[v]) / 3.0;
    }
    Query q;
    const float scale = soup_scale(in);
    for (int a = 0; a < 3; ++a) q.ray.origin[a] = double(coordinate(in, scale, used));
    q.ray.dir = target - q.ray.origin;
    // Normalized (as camera rays are), a ray into a tiny soup takes the wide path's float slab test with
    // distances of the soup's size, denormals included; unnormalized its components are too small for it.
    if (in.ConsumeBool() && q.ray.dir != glm::dvec3(0)) q.ray.dir = glm::normalize(q.ray.dir);
    if (in.ConsumeBool()) q.t_max = 1;  // a shadow ray's range: up to the target
    q.t_min = in.ConsumeBool() ? 0.0 : 1e-9;
    const glm::dvec3& d = q.ray.dir;
    if (!std::isfinite(d.x + d.y + d.z) || d == glm::dvec3(0)) continue;  // a NaN or infinite origin
    loadable = loadable && within_scene_extent(q.ray.origin);
    out.push_back(q);
  }
  return out;
}

// Every rung of the ladder, built once.
struct Rungs {
  std::vector<std::unique_ptr<raytrace::Accelerator>> rung;  // in kAccelNames' order
  raytrace::Bvh bvh;  // for the packet traversal
  explicit Rungs(const Scene& scene) : bvh(scene, 1) {
    for (const auto& [accel, name] : kAccelNames) rung.push_back(raytrace::make_accelerator(scene, accel, 1));
  }
};

// Every rung and the packet traversal against the brute-force loop, for one ray-triangle variant.
void trace(const Scene& scene, const Rungs& rungs_, const std::vector<Query>& queries,
           const geometry::RayTriangleTest& test, bool compare) {
  using namespace raytrace;
  const AllPrimitives all{scene};
  Counters counters;
  const auto& rungs = rungs_.rung;
  std::vector<std::optional<PrimitiveHit>> truths;
  for (const Query& q : queries) {
    truths.push_back(all.closest(q.ray, q.t_min, q.t_max, test, counters));
    const bool blocked = all.occluded(q.ray, q.t_min, q.t_max, test, counters);
    for (size_t r = 1; r < rungs.size(); ++r) {  // rung 0, "none", is the brute-force loop itself
      const auto hit = rungs[r]->closest(q.ray, q.t_min, q.t_max, test, counters);
      const bool occluded = rungs[r]->occluded(q.ray, q.t_min, q.t_max, test, counters);
      if (compare && !same_hit(truths.back(), hit))
        invariant_failed(std::string("--accel ") + std::string(kAccelNames[r].second) + ": another closest hit");
      if (compare && occluded != blocked)
        invariant_failed(std::string("--accel ") + std::string(kAccelNames[r].second) + ": another shadow answer");
    }
  }
  // The packet traversal: the queries as one packet (kMaxRays fit in one), each ray's answer closest()'s.
  RayPacket packet;
  for (const Query& q : queries) {
    packet.ray[packet.count] = q.ray;
    packet.t_min[packet.count] = q.t_min;
    packet.t_max[packet.count++] = q.t_max;
  }
  std::optional<PrimitiveHit> hits[RayPacket::kSize];
  rungs_.bvh.closest_packet(packet, test, hits, counters);
  for (int r = 0; r < packet.count; ++r)
    if (compare && !same_hit(hits[r], truths[size_t(r)])) invariant_failed("closest_packet: another closest hit");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  Soup soup = make_soup(in);
  const Scene& scene = soup.scene;
  check_binary_tree(scene, raytrace::BvhSplit::Sah);
  check_binary_tree(scene, raytrace::BvhSplit::Median);
  const raytrace::KdTree kd(scene);
  if (kd.depth() > 128) invariant_failed("kd-tree: depth beyond its stack");
  const raytrace::UniformGrid grid(scene);
  const glm::ivec3 n = grid.resolution();
  if (glm::any(glm::lessThan(n, glm::ivec3(1))) ||
      glm::any(glm::greaterThan(n, glm::ivec3(raytrace::UniformGrid::kMaxSide))))
    invariant_failed("grid: resolution out of range");
  bool loadable = soup.loadable;
  const std::vector<Query> queries = make_queries(in, scene, loadable);
  const geometry::RayTriangleTest variants[] = {{RayTriangleMethod::Watertight, Precision::Double},
                                                {RayTriangleMethod::Watertight, Precision::Float},
                                                {RayTriangleMethod::MollerTrumbore, Precision::Float}};
  const Rungs rungs(scene);
  for (const auto& test : variants)
    if (loadable || test.precision == Precision::Float) trace(scene, rungs, queries, test, loadable);
  return 0;
}
