#include "raytrace/bvh4.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__x86_64__) || defined(__i386__)
#define RASTRAY_X86 1
#include <immintrin.h>

#include "raytrace/watertight4.h"
#endif

namespace rastray::raytrace {

// Step 1: collapse. The root of the 4-wide tree is node 0.
Bvh4::Bvh4(const Scene& scene, const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims) : scene_(scene) {
  size_t binary_leaves = 0;
  for (const BvhNode& n : nodes) binary_leaves += n.count > 0;
  leaves_.reserve(binary_leaves);
  nodes_.reserve(binary_leaves / 3 + 2);
  collapse(nodes, prims, 0);
}

int32_t Bvh4::collapse(const std::vector<BvhNode>& nodes, const std::vector<uint32_t>& prims, uint32_t binary_node) {
  const int32_t index = int32_t(nodes_.size());
  nodes_.push_back(Node{});
  // Gather up to four children: open the largest inner child while there is room.
  uint32_t kids[4];
  int n = 0;
  const BvhNode& b = nodes[binary_node];
  if (b.count > 0) {
    kids[n++] = binary_node;  // the whole tree is one leaf
  } else {
    kids[n++] = binary_node + 1;
    kids[n++] = b.first;
    while (n < 4) {
      int open = -1;
      float area = -1;
      for (int i = 0; i < n; ++i)
        if (nodes[kids[i]].count == 0 && nodes[kids[i]].bounds.half_area() > area) {
          open = i;
          area = nodes[kids[i]].bounds.half_area();
        }
      if (open < 0) break;
      uint32_t k = kids[open];
      kids[open] = k + 1;
      kids[n++] = nodes[k].first;
    }
  }
  int32_t child[4] = {kEmpty, kEmpty, kEmpty, kEmpty};
  for (int i = 0; i < n; ++i) {
    const BvhNode& k = nodes[kids[i]];
    child[i] = k.count > 0 ? make_leaf(k, prims) : collapse(nodes, prims, kids[i]);
  }
  // nodes_ may have grown (and moved) in the recursion: fill the node by index now.
  Node& node = nodes_[size_t(index)];
  for (int i = 0; i < 4; ++i) {
    Bounds box;  // empty lanes keep an inverted box (lo = +big, hi = -big): every ray misses it
    if (i < n) box = nodes[kids[i]].bounds;
    else box.lo = glm::vec3(INFINITY), box.hi = glm::vec3(-INFINITY);
    for (int a = 0; a < 3; ++a) {
      node.bounds[0][a][i] = box.lo[a];
      node.bounds[1][a][i] = box.hi[a];
    }
    node.child[i] = child[i];
  }
  return index;
}

// Step 2: a binary leaf's primitives as one block of lanes.
int32_t Bvh4::make_leaf(const BvhNode& leaf, const std::vector<uint32_t>& prims) {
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
  leaves_.push_back(l);
  return ~int32_t(leaves_.size() - 1);
}

#if RASTRAY_X86

bool Bvh4::supported() { return __builtin_cpu_supports("avx2"); }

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
  __m128 inv[3], origin_near[3], origin_far[3];
  int near[3];  // 0: lo is the near bound (d >= 0), 1: hi is

  explicit SlabRay(const geometry::Ray& ray) {
    for (int a = 0; a < 3; ++a) {
      double inv_d = 1.0 / ray.dir[a];
      double o = ray.origin[a];
      near[a] = inv_d < 0 ? 1 : 0;
      // The near distance from the origin rounded toward the near bound's far side, the far distance the other
      // way: each is then a bound on the exact distance before the float rounding of - and * (pbrt's gamma).
      float lo = round_down(o), hi = round_up(o);
      origin_near[a] = _mm_set1_ps(near[a] ? lo : hi);
      origin_far[a] = _mm_set1_ps(near[a] ? hi : lo);
      inv[a] = _mm_set1_ps(float(inv_d));
    }
  }
};

// Four boxes at once: the lanes the ray enters within [t_min, limit], and where it enters them.
__attribute__((target("avx2"))) inline int boxes4(const Bvh4::Node& node, const SlabRay& r, __m128 t_min, __m128 limit,
                                                  __m128& t_enter) {
  __m128 enter = t_min, exit = _mm_set1_ps(INFINITY);
  for (int a = 0; a < 3; ++a) {
    __m128 t_near = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[r.near[a]][a]), r.origin_near[a]), r.inv[a]);
    __m128 t_far = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[1 - r.near[a]][a]), r.origin_far[a]), r.inv[a]);
    enter = _mm_max_ps(t_near, enter);  // a NaN distance (origin on a slab of a flat axis) leaves enter as it was
    exit = _mm_min_ps(t_far, exit);
  }
  exit = _mm_mul_ps(exit, _mm_set1_ps(kWiden));
  t_enter = enter;
  return _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(enter, exit), _mm_cmple_ps(enter, limit)));
}

struct StackEntry {
  int32_t node;
  float t_enter;
};
constexpr int kStack = 3 * kBvhMaxDepth + 4;

// The traversal limit for boxes: the closest hit so far, rounded up to float and widened like the exits.
inline float box_limit(double t) { return round_up(t) * kWiden; }

// Step 5 inside the closest-hit traversal: a leaf's lanes in order, as the scalar loop would take them.
__attribute__((target("avx2"))) void leaf_closest(const Scene& scene, const Bvh4::Leaf& leaf, const geometry::Ray& ray,
                                                  const WatertightRay& wray, double t_min, double t_max,
                                                  PrimitiveHit& best, bool& found, Counters& counters) {
  counters.intersection_tests += leaf.count;
  LaneResults lanes;
  watertight4(leaf, wray, t_min, found ? std::nextafter(best.t, INFINITY) : t_max, lanes);
  const int todo = lanes.hit | lanes.tie | leaf.scalar_lanes;
  if (!todo) return;
  static const geometry::RayTriangleTest kTest{RayTriangleMethod::Watertight, Precision::Double};
  for (int i = 0; i < leaf.count; ++i) {
    if (!(todo >> i & 1)) continue;
    const double limit = found ? std::nextafter(best.t, INFINITY) : t_max;  // as the scalar loop, lane by lane
    std::optional<PrimitiveHit> h;
    if ((lanes.tie | leaf.scalar_lanes) >> i & 1) {
      h = intersect_primitive(scene, kTest, leaf.prim[i], ray, t_min, limit);  // tie rule, or a sphere
    } else {
      // The scalar test's last steps, on this lane's numbers: the range check again (limit may have
      // shrunk since the four lanes ran), then the division.
      double det = lanes.det[i], t_scaled = lanes.t_scaled[i];
      double abs_det = std::abs(det), signed_t = det < 0 ? -t_scaled : t_scaled;
      if (!(signed_t > t_min * abs_det && signed_t < limit * abs_det)) continue;
      double inv_det = 1.0 / det;
      h = PrimitiveHit{leaf.prim[i], t_scaled * inv_det, lanes.v[i] * inv_det, lanes.w[i] * inv_det};
    }
    if (h && (!found || closer(h->t, h->prim, best))) {
      best = *h;
      found = true;
    }
  }
}

__attribute__((target("avx2"))) bool leaf_occluded(const Scene& scene, const Bvh4::Leaf& leaf, const geometry::Ray& ray,
                                                   const WatertightRay& wray, double t_min, double t_max,
                                                   Counters& counters) {
  counters.intersection_tests += leaf.count;
  LaneResults lanes;
  watertight4(leaf, wray, t_min, t_max, lanes);
  if (lanes.hit) return true;
  static const geometry::RayTriangleTest kTest{RayTriangleMethod::Watertight, Precision::Double};
  const int scalar = lanes.tie | leaf.scalar_lanes;
  for (int i = 0; i < leaf.count; ++i)
    if ((scalar >> i & 1) && intersect_primitive(scene, kTest, leaf.prim[i], ray, t_min, t_max)) return true;
  return false;
}

// Step 4: ordered traversal, closest hit.
__attribute__((target("avx2"))) std::optional<PrimitiveHit> closest_avx2(const Scene& scene, const Bvh4& bvh,
                                                                         const geometry::Ray& ray, const SlabRay& slab,
                                                                         double t_min, double t_max, Counters& counters) {
  const WatertightRay wray(ray);
  const __m128 t_min4 = _mm_set1_ps(round_down(t_min));
  PrimitiveHit best;
  best.t = t_max;
  bool found = false;
  float limit = box_limit(t_max);
  StackEntry stack[kStack];
  int top = 0;
  int32_t node = 0;
  while (true) {
    if (node >= 0) {
      // Inner node: the four boxes; go on into the nearest, stack the others far to near.
      ++counters.bvh_nodes_visited;
      const Bvh4::Node& n = bvh.nodes()[size_t(node)];
      __m128 t_enter4;
      int mask = boxes4(n, slab, t_min4, _mm_set1_ps(limit), t_enter4);
      alignas(16) float t_enter[4];
      _mm_store_ps(t_enter, t_enter4);
      StackEntry hit[4];
      int count = 0;
      for (int i = 0; i < 4; ++i)
        if ((mask >> i & 1) && n.child[i] != Bvh4::kEmpty) {
          // Insertion by entry distance: hit[] stays sorted near to far.
          int j = count++;
          for (; j > 0 && hit[j - 1].t_enter > t_enter[i]; --j) hit[j] = hit[j - 1];
          hit[j] = {n.child[i], t_enter[i]};
        }
      if (count > 0) {
        for (int j = count - 1; j > 0; --j) stack[top++] = hit[j];
        node = hit[0].node;
        continue;
      }
    } else {
      // Leaf: its triangles four at once; the box limit follows the closest hit.
      ++counters.bvh_nodes_visited;
      leaf_closest(scene, bvh.leaves()[size_t(~node)], ray, wray, t_min, t_max, best, found, counters);
      if (found) limit = box_limit(best.t);
    }
    // Back up the stack, skipping boxes entered beyond the closest hit found since they were stacked.
    while (top > 0 && stack[top - 1].t_enter > limit) --top;
    if (top == 0) break;
    node = stack[--top].node;
  }
  if (!found) return std::nullopt;
  return best;
}

__attribute__((target("avx2"))) bool occluded_avx2(const Scene& scene, const Bvh4& bvh, const geometry::Ray& ray,
                                                   const SlabRay& slab, double t_min, double t_max, Counters& counters) {
  const WatertightRay wray(ray);
  const __m128 t_min4 = _mm_set1_ps(round_down(t_min)), limit4 = _mm_set1_ps(box_limit(t_max));
  int32_t stack[kStack];
  int top = 0;
  int32_t node = 0;
  while (true) {
    if (node >= 0) {
      ++counters.bvh_nodes_visited;
      const Bvh4::Node& n = bvh.nodes()[size_t(node)];
      __m128 t_enter4;
      int mask = boxes4(n, slab, t_min4, limit4, t_enter4);
      for (int i = 0; i < 4; ++i)
        if ((mask >> i & 1) && n.child[i] != Bvh4::kEmpty) stack[top++] = n.child[i];
    } else {
      ++counters.bvh_nodes_visited;
      if (leaf_occluded(scene, bvh.leaves()[size_t(~node)], ray, wray, t_min, t_max, counters)) return true;
    }
    if (top == 0) break;
    node = stack[--top];
  }
  return false;
}

}  // namespace

bool Bvh4::traceable(const geometry::Ray& ray, double t_min) {
  for (int a = 0; a < 3; ++a) {
    double o = std::abs(ray.origin[a]), d = std::abs(ray.dir[a]);
    if (!(o <= 1e30) || !(d == 0 || (d >= 1e-30 && d <= 1e30))) return false;
  }
  return t_min >= 0;
}

std::optional<PrimitiveHit> Bvh4::closest(const geometry::Ray& ray, double t_min, double t_max, Counters& counters) const {
  return closest_avx2(scene_, *this, ray, SlabRay(ray), t_min, t_max, counters);
}

bool Bvh4::occluded(const geometry::Ray& ray, double t_min, double t_max, Counters& counters) const {
  return occluded_avx2(scene_, *this, ray, SlabRay(ray), t_min, t_max, counters);
}

#else

bool Bvh4::supported() { return false; }
bool Bvh4::traceable(const geometry::Ray&, double) { return false; }
std::optional<PrimitiveHit> Bvh4::closest(const geometry::Ray&, double, double, Counters&) const { return std::nullopt; }
bool Bvh4::occluded(const geometry::Ray&, double, double, Counters&) const { return false; }

#endif

}  // namespace rastray::raytrace
