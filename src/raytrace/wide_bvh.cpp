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

#include "raytrace/wide_bvh_steps.h"
#endif

namespace rastray::raytrace {

// Step 1: collapse. The root of the wide tree is node 0. The arrays are sized exactly first (a counting pass:
// one wide leaf per binary leaf, and the nodes the collapse will make), then every node and leaf is written
// once, in place: no array grows, and no subtree is built apart and copied over.
WideBvh::WideBvh(const Scene& scene, const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims, int threads)
    : scene_(scene), bounds_(nodes[0].bounds) {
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

using namespace wide_steps;

__attribute__((target("avx2"))) bool leaf_occluded(const Scene& scene, const WideBvh::Leaf& leaf,
                                                   const geometry::Ray& ray, const WatertightRay& wray, double t_min,
                                                   double t_max) {
  LaneResults lanes;
  watertight4(leaf, wray, t_min, t_max, lanes);
  static const geometry::RayTriangleTest kTest{RayTriangleMethod::Watertight, Precision::Double};
  // A lane's hit still has to clear the triangle's near-origin bound (occludes(), as every shadow loop asks):
  // hit lanes go to the scalar test too, which gives the lane's bits and then the bound. Only hits pay.
  const int scalar = lanes.tie | leaf.scalar_lanes | lanes.hit;
  for (int i = 0; i < leaf.count; ++i)
    if ((scalar >> i & 1) && occludes(scene, kTest, leaf.prim[i], ray, t_min, t_max)) return true;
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
