#include "raytrace/wide_bvh.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/util/huge_pages.h"
#include "common/util/parallel.h"

#if defined(__x86_64__) || defined(__i386__)
#define RASTRAY_X86 1
#include <immintrin.h>

#include "raytrace/watertight4.h"
#endif

namespace rastray::raytrace {

// Step 1: collapse. The root of the wide tree is node 0. The arrays are sized exactly first (a counting pass:
// one wide leaf per binary leaf, and the nodes the collapse will make), then every node and leaf is written
// once, in place: no array grows, and no subtree is built apart and copied over.
WideBvh::WideBvh(const Scene& scene, const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims, int threads)
    : scene_(scene) {
  // A tree that is one leaf still gets a root node (with that leaf as its one child): traversal starts at a node.
  const Count all = nodes[0].count > 0 ? Count{1, 1} : count_under(nodes, 0);
  parts_.leaves.resize(all.leaves);  // uninitialized (common/util/uninitialized.h): each is written below
  parts_.nodes.resize(all.nodes);
  threads = resolve_threads(threads);
  if (threads == 1 || nodes.size() < kParallelCollapseMin || nodes[0].count > 0) {
    Cursor at;
    collapse(nodes, prims, 0, at);
    return;
  }
  // Step 1b: the root's children's subtrees collapse on all threads, each into its own stretch of the arrays,
  // the stretches in child order: where the recursion on one thread would put them, element for element.
  Children kids = gather_children(nodes, 0);
  Cursor start[kWidth];
  Cursor next{1, 0};  // node 0 is the root
  for (int i = 0; i < kids.n; ++i) {
    start[i] = next;
    const BvhNode& k = nodes[kids.binary[i]];
    const Count c = k.count > 0 ? Count{0, 1} : count_under(nodes, kids.binary[i]);
    next.node += int32_t(c.nodes);
    next.leaf += int32_t(c.leaves);
  }
  int32_t child[kWidth];
  parallel_for(size_t(kids.n), 1, threads, [&](size_t b, size_t e, int) {
    for (size_t i = b; i < e; ++i) {
      const BvhNode& k = nodes[kids.binary[i]];
      Cursor at = start[i];
      child[i] = k.count > 0 ? make_leaf(k, prims, at) : collapse(nodes, prims, kids.binary[i], at);
    }
  });
  fill_node(parts_.nodes[0], nodes, kids, child);
}

// How many wide nodes and leaves the collapse of binary_node's subtree makes (binary_node an inner node).
WideBvh::Count WideBvh::count_under(const std::vector<BvhNode>& nodes, uint32_t binary_node) {
  if (nodes[binary_node].count > 0) return {0, 1};
  Count c{1, 0};
  const Children kids = gather_children(nodes, binary_node);
  for (int i = 0; i < kids.n; ++i) {
    const Count k = count_under(nodes, kids.binary[i]);
    c.nodes += k.nodes;
    c.leaves += k.leaves;
  }
  return c;
}

// Up to eight children of an inner binary node: open the largest inner child while there is room.
WideBvh::Children WideBvh::gather_children(const std::vector<BvhNode>& nodes, uint32_t binary_node) {
  Children kids;
  const BvhNode& b = nodes[binary_node];
  if (b.count > 0) {
    kids.binary[kids.n++] = binary_node;  // the whole tree is one leaf
    return kids;
  }
  kids.binary[kids.n++] = binary_node + 1;
  kids.binary[kids.n++] = b.first;
  while (kids.n < kWidth) {
    int open = -1;
    float area = -1;
    for (int i = 0; i < kids.n; ++i)
      if (nodes[kids.binary[i]].count == 0 && nodes[kids.binary[i]].bounds.half_area() > area) {
        open = i;
        area = nodes[kids.binary[i]].bounds.half_area();
      }
    if (open < 0) break;
    uint32_t k = kids.binary[open];
    kids.binary[open] = k + 1;
    kids.binary[kids.n++] = nodes[k].first;
  }
  return kids;
}

// The wide node's lanes: the children's boxes and indices.
void WideBvh::fill_node(Node& node, const std::vector<BvhNode>& nodes, const Children& kids, const int32_t* child) {
  for (int i = 0; i < kWidth; ++i) {
    Bounds box;  // empty lanes keep an inverted box (lo = +big, hi = -big): every ray misses it
    if (i < kids.n)
      box = nodes[kids.binary[i]].bounds;
    else
      box.lo = glm::vec3(INFINITY), box.hi = glm::vec3(-INFINITY);
    for (int a = 0; a < 3; ++a) {
      node.bounds[0][a][i] = box.lo[a];
      node.bounds[1][a][i] = box.hi[a];
    }
    node.child[i] = i < kids.n ? child[i] : kEmpty;
  }
}

int32_t WideBvh::collapse(const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims, uint32_t binary_node,
                          Cursor& at) {
  const int32_t index = at.node++;
  Children kids = gather_children(nodes, binary_node);
  int32_t child[kWidth];
  for (int i = 0; i < kids.n; ++i) {
    const BvhNode& k = nodes[kids.binary[i]];
    child[i] = k.count > 0 ? make_leaf(k, prims, at) : collapse(nodes, prims, kids.binary[i], at);
  }
  fill_node(parts_.nodes[size_t(index)], nodes, kids, child);
  return index;
}

// Step 2: a binary leaf's primitives as one block of lanes.
int32_t WideBvh::make_leaf(const BvhNode& leaf, const std::vector<uint32_t>& prims, Cursor& at) {
  Leaf l{};
  l.count = uint8_t(leaf.count);
  for (uint32_t i = 0; i < leaf.count; ++i) {
    uint32_t prim = prims[leaf.first + i];
    l.prim[i] = prim;
    if (prim >= scene_.triangles.size()) {
      l.scalar_lanes |= uint8_t(1u << i);  // a sphere
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = scene_.positions[scene_.triangles[prim].v[k]];
      for (int a = 0; a < 3; ++a) l.p[k][a][i] = p[a];
    }
  }
  const int32_t index = at.leaf++;
  parts_.leaves[size_t(index)] = l;
  return ~index;
}

#if RASTRAY_X86

bool WideBvh::supported() { return __builtin_cpu_supports("avx2"); }

namespace {

// pbrt's gamma(3) for float, and the widening 1 + 2 gamma(3) rounded up.
constexpr float kGamma3f = 3 * FLT_EPSILON / 2 / (1 - 3 * FLT_EPSILON / 2);
const float kWiden = std::nextafter(1.0f + 2 * kGamma3f, INFINITY);

// The float next to f toward +inf (toward -inf with down): one step of its bit pattern, without a libm call.
inline float float_step(float f, bool up) {
  if (f == 0) return up ? FLT_TRUE_MIN : -FLT_TRUE_MIN;
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  bits += (f > 0) == up ? 1 : -1;  // away from zero when the step goes that way, toward it otherwise
  std::memcpy(&f, &bits, 4);
  return f;
}
// x rounded to a float toward -inf / +inf (x finite or infinite; float(x) rounds to nearest).
inline float round_down(double x) {
  float f = float(x);
  return double(f) > x ? float_step(f, false) : f;
}
inline float round_up(double x) {
  float f = float(x);
  return double(f) < x ? float_step(f, true) : f;
}

// Step 3's per-ray part: which bound is near on each axis, the origin rounded outward, 1/d in float.
struct SlabRay {
  __m256 inv[3], origin_near[3], origin_far[3];
  int near[3];  // 0: lo is the near bound (d >= 0), 1: hi is

  __attribute__((target("avx2"))) explicit SlabRay(const geometry::Ray& ray) {
    for (int a = 0; a < 3; ++a) {
      double inv_d = 1.0 / ray.dir[a];
      double o = ray.origin[a];
      near[a] = inv_d < 0 ? 1 : 0;
      // The near distance from the origin rounded toward the near bound's far side, the far distance the other
      // way: each is then a bound on the exact distance before the float rounding of - and * (pbrt's gamma).
      float lo = round_down(o), hi = round_up(o);
      origin_near[a] = _mm256_set1_ps(near[a] ? lo : hi);
      origin_far[a] = _mm256_set1_ps(near[a] ? hi : lo);
      inv[a] = _mm256_set1_ps(float(inv_d));
    }
  }
};

// Eight boxes at once: the lanes the ray enters within [t_min, limit], and where it enters them.
__attribute__((target("avx2"))) inline int boxes8(const WideBvh::Node& node, const SlabRay& r, __m256 t_min,
                                                  __m256 limit, __m256& t_enter) {
  __m256 enter = t_min, exit = _mm256_set1_ps(INFINITY);
  for (int a = 0; a < 3; ++a) {
    __m256 t_near = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[r.near[a]][a]), r.origin_near[a]), r.inv[a]);
    __m256 t_far =
        _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[1 - r.near[a]][a]), r.origin_far[a]), r.inv[a]);
    enter = _mm256_max_ps(t_near, enter);  // a NaN distance (origin on a slab of a flat axis) leaves enter as it was
    exit = _mm256_min_ps(t_far, exit);
  }
  exit = _mm256_mul_ps(exit, _mm256_set1_ps(kWiden));
  t_enter = enter;
  return _mm256_movemask_ps(
      _mm256_and_ps(_mm256_cmp_ps(enter, exit, _CMP_LE_OQ), _mm256_cmp_ps(enter, limit, _CMP_LE_OQ)));
}

// Asks for a child's memory now: it is walked after the nearer children.
inline void prefetch_child(const WideBvh& bvh, int32_t child) {
  const char* p = child >= 0 ? reinterpret_cast<const char*>(&bvh.nodes()[size_t(child)])
                             : reinterpret_cast<const char*>(&bvh.leaves()[size_t(~child)]);
  _mm_prefetch(p, _MM_HINT_T0);
  _mm_prefetch(p + 64, _MM_HINT_T0);
  _mm_prefetch(p + 128, _MM_HINT_T0);
}

struct StackEntry {
  int32_t node;
  float t_enter;
};
constexpr int kStack = (WideBvh::kWidth - 1) * kBvhMaxDepth + 8;

// The traversal limit for boxes: the closest hit so far, rounded up to float and widened like the exits.
inline float box_limit(double t) { return round_up(t) * kWiden; }

// Step 5 inside the closest-hit traversal: a leaf's lanes in order, as the scalar loop would take them.
__attribute__((target("avx2"))) void leaf_closest(const Scene& scene, const WideBvh::Leaf& leaf,
                                                  const geometry::Ray& ray, const WatertightRay& wray, double t_min,
                                                  double t_max, PrimitiveHit& best, bool& found) {
  LaneResults lanes;
  watertight4(leaf, wray, t_min, t_max, lanes);  // the whole range, then closer(), as the scalar loop
  const int todo = lanes.hit | lanes.tie | leaf.scalar_lanes;
  if (!todo) return;
  static const geometry::RayTriangleTest kTest{RayTriangleMethod::Watertight, Precision::Double};
  for (int i = 0; i < leaf.count; ++i) {
    if (!(todo >> i & 1)) continue;
    std::optional<PrimitiveHit> h;
    if ((lanes.tie | leaf.scalar_lanes) >> i & 1) {
      h = intersect_primitive(scene, kTest, leaf.prim[i], ray, t_min, t_max);  // tie rule, or a sphere
    } else {
      // The scalar test's last steps, on this lane's numbers: the range check, then the division.
      double det = lanes.det[i], t_scaled = lanes.t_scaled[i];
      double abs_det = std::abs(det), signed_t = det < 0 ? -t_scaled : t_scaled;
      if (!(signed_t > t_min * abs_det && signed_t < t_max * abs_det)) continue;
      double inv_det = 1.0 / det;
      h = PrimitiveHit{leaf.prim[i], t_scaled * inv_det, lanes.v[i] * inv_det, lanes.w[i] * inv_det};
    }
    if (h && (!found || closer(scene, kTest, ray, *h, best))) {
      best = *h;
      found = true;
    }
  }
}

__attribute__((target("avx2"))) bool leaf_occluded(const Scene& scene, const WideBvh::Leaf& leaf,
                                                   const geometry::Ray& ray, const WatertightRay& wray, double t_min,
                                                   double t_max) {
  LaneResults lanes;
  watertight4(leaf, wray, t_min, t_max, lanes);
  if (lanes.hit) return true;
  static const geometry::RayTriangleTest kTest{RayTriangleMethod::Watertight, Precision::Double};
  const int scalar = lanes.tie | leaf.scalar_lanes;
  for (int i = 0; i < leaf.count; ++i)
    if ((scalar >> i & 1) && intersect_primitive(scene, kTest, leaf.prim[i], ray, t_min, t_max)) return true;
  return false;
}

// Step 4: ordered traversal, closest hit. Counts go to locals, then once into `counters`.
__attribute__((target("avx2"))) std::optional<PrimitiveHit> closest_avx2(const Scene& scene, const WideBvh& bvh,
                                                                         const geometry::Ray& ray, double t_min,
                                                                         double t_max, Counters& counters) {
  const SlabRay slab(ray);
  std::optional<WatertightRay> wray;  // the triangle test's per-ray part, at the first leaf (many rays reach none)
  const __m256 t_min8 = _mm256_set1_ps(round_down(t_min));
  PrimitiveHit best;
  best.t = t_max;
  bool found = false;
  float limit = box_limit(t_max);
  uint64_t visited = 0, tests = 0;
  StackEntry stack[kStack];
  int top = 0;
  int32_t node = 0;
  while (true) {
    ++visited;
    if (node >= 0) {
      // Inner node: the eight boxes; go on into the nearest hit child, stack the others far to near.
      const WideBvh::Node& n = bvh.nodes()[size_t(node)];
      __m256 t_enter8;
      int mask = boxes8(n, slab, t_min8, _mm256_set1_ps(limit), t_enter8);
      if (mask != 0) {
        alignas(32) float t_enter[WideBvh::kWidth];
        _mm256_store_ps(t_enter, t_enter8);
        StackEntry hit[WideBvh::kWidth];
        int count = 0;
        for (; mask; mask &= mask - 1) {
          int i = __builtin_ctz(unsigned(mask));
          prefetch_child(bvh, n.child[i]);
          int j = count++;  // insertion by entry distance: hit[] stays sorted near to far
          for (; j > 0 && hit[j - 1].t_enter > t_enter[i]; --j) hit[j] = hit[j - 1];
          hit[j] = {n.child[i], t_enter[i]};
        }
        for (int j = count - 1; j > 0; --j) stack[top++] = hit[j];
        node = hit[0].node;
        continue;
      }
    } else {
      // Leaf: its triangles four at once; the box limit follows the closest hit.
      const WideBvh::Leaf& leaf = bvh.leaves()[size_t(~node)];
      tests += leaf.count;
      if (!wray) wray.emplace(ray);
      leaf_closest(scene, leaf, ray, *wray, t_min, t_max, best, found);
      if (found) limit = box_limit(best.t);
    }
    // Back up the stack, skipping boxes entered beyond the closest hit found since they were stacked.
    while (top > 0 && stack[top - 1].t_enter > limit) --top;
    if (top == 0) break;
    node = stack[--top].node;
  }
  counters.bvh_nodes_visited += visited;
  counters.intersection_tests += tests;
  if (!found) return std::nullopt;
  return best;
}

__attribute__((target("avx2"))) bool occluded_avx2(const Scene& scene, const WideBvh& bvh, const geometry::Ray& ray,
                                                   double t_min, double t_max, Counters& counters) {
  const SlabRay slab(ray);
  std::optional<WatertightRay> wray;
  const __m256 t_min8 = _mm256_set1_ps(round_down(t_min)), limit8 = _mm256_set1_ps(box_limit(t_max));
  uint64_t visited = 0, tests = 0;
  int32_t stack[kStack];
  int top = 0;
  int32_t node = 0;
  bool blocked = false;
  while (true) {
    ++visited;
    if (node >= 0) {
      const WideBvh::Node& n = bvh.nodes()[size_t(node)];
      __m256 t_enter8;
      for (int mask = boxes8(n, slab, t_min8, limit8, t_enter8); mask; mask &= mask - 1) {
        int32_t child = n.child[__builtin_ctz(unsigned(mask))];
        prefetch_child(bvh, child);
        stack[top++] = child;
      }
    } else {
      const WideBvh::Leaf& leaf = bvh.leaves()[size_t(~node)];
      tests += leaf.count;
      if (!wray) wray.emplace(ray);
      if (leaf_occluded(scene, leaf, ray, *wray, t_min, t_max)) {
        blocked = true;  // any hit ends the query
        break;
      }
    }
    if (top == 0) break;
    node = stack[--top];
  }
  counters.bvh_nodes_visited += visited;
  counters.intersection_tests += tests;
  return blocked;
}

}  // namespace

bool WideBvh::traceable(const geometry::Ray& ray, double t_min) {
  for (int a = 0; a < 3; ++a) {
    double o = std::abs(ray.origin[a]), d = std::abs(ray.dir[a]);
    if (!(o <= 1e30) || !(d == 0 || (d >= 1e-30 && d <= 1e30))) return false;
  }
  return t_min >= 0;
}

std::optional<PrimitiveHit> WideBvh::closest(const geometry::Ray& ray, double t_min, double t_max,
                                             Counters& counters) const {
  return closest_avx2(scene_, *this, ray, t_min, t_max, counters);
}

bool WideBvh::occluded(const geometry::Ray& ray, double t_min, double t_max, Counters& counters) const {
  return occluded_avx2(scene_, *this, ray, t_min, t_max, counters);
}

#else

bool WideBvh::supported() { return false; }
bool WideBvh::traceable(const geometry::Ray&, double) { return false; }
std::optional<PrimitiveHit> WideBvh::closest(const geometry::Ray&, double, double, Counters&) const {
  return std::nullopt;
}
bool WideBvh::occluded(const geometry::Ray&, double, double, Counters&) const { return false; }

#endif

}  // namespace rastray::raytrace
