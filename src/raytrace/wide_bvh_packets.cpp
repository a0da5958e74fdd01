// Packets: up to eight coherent rays (a row's eight neighbouring camera rays) walk the 8-wide tree together,
// so each node is loaded once for all of them and the stack work is shared (Wald et al., "Interactive
// Rendering with Coherent Ray Tracing", 2001; Embree's rtcIntersect8).
//
//   Step P1, the packet's slab data: lane r holds ray r's SlabRay numbers (1/d, the origin rounded outward).
//     The near bound of an axis must be the same for every ray of the packet; a packet whose directions
//     differ in sign on some axis (it straddles the image's centre line) takes the single-ray path ray by ray.
//   Step P1b, the scene's box first (the binary root's): a packet that misses it is done after one box test.
//   Step P2, a child box against all eight rays at once: the operations of boxes8 for one ray and eight
//     boxes, here for one box and eight rays, lane by lane the same numbers; a ray takes part only while it
//     is active, that is, while its own box tests have entered every node on the way down.
//   Step P3, ordered traversal: the children some active ray enters, nearest first (by the entry distance of
//     their first ray), the others stacked with their rays' entry distances; popped, a child keeps only the
//     rays whose closest hit so far is not nearer than where they enter it (each ray's own limit).
//   Step P4, leaves: each active ray through leaf_closest, the single-ray path's leaf test (the 4-wide double
//     watertight test, the lanes in order with the scalar loop's rule, zero edge values and spheres to the
//     scalar test); its limit then follows its closest hit.
//
// A leaf's test keeps a ray's closest hit whatever the order leaves come in (closer() decides, not the order),
// and a ray meets every leaf whose box its own test enters before its closest hit: the leaves its
// single-ray walk meets and perhaps more (a box the packet entered before the ray's hit shrank its limit).
// So each ray's hit is the single-ray path's, bit for bit.
//
// Counters on this path: bvh_nodes_visited counts, per ray, the wide nodes and leaves it was active in
// (summed over the packet; a ray that misses the scene's box counts one, as its root); intersection_tests
// the primitives of the leaves each ray was tested against.
#include "raytrace/wide_bvh.h"

#if defined(__x86_64__) || defined(__i386__)
#include "raytrace/wide_bvh_steps.h"

namespace rastray::raytrace {

namespace {

using namespace wide_steps;

// Step P1: lane r is ray r's SlabRay.
struct SlabPacket {
  __m256 inv[3], origin_near[3], origin_far[3];
  int near[3] = {0, 0, 0};  // shared by the packet's rays
};

// False when the rays in `rays` do not share each axis's near bound.
__attribute__((target("avx2"))) bool make_slab_packet(const RayPacket& packet, int rays, SlabPacket& out) {
  alignas(32) float inv[3][8] = {}, origin_near[3][8] = {}, origin_far[3][8] = {};
  bool first = true;
  for (int m = rays; m; m &= m - 1) {
    const int r = __builtin_ctz(unsigned(m));
    const SlabRay s(packet.ray[r]);
    for (int a = 0; a < 3; ++a) {
      if (first) out.near[a] = s.near[a];
      if (s.near[a] != out.near[a]) return false;
      inv[a][r] = _mm256_cvtss_f32(s.inv[a]);
      origin_near[a][r] = _mm256_cvtss_f32(s.origin_near[a]);
      origin_far[a][r] = _mm256_cvtss_f32(s.origin_far[a]);
    }
    first = false;
  }
  for (int a = 0; a < 3; ++a) {
    out.inv[a] = _mm256_load_ps(inv[a]);
    out.origin_near[a] = _mm256_load_ps(origin_near[a]);
    out.origin_far[a] = _mm256_load_ps(origin_far[a]);
  }
  return true;
}

// Step P2: a box, bound(b, a) its lo (b = 0) or hi (b = 1) on axis a, against the eight rays; returns the rays
// that enter it within [t_min, limit] and where they enter it.
template <class Bound>
__attribute__((target("avx2"))) inline int box_rays(Bound bound, const SlabPacket& p, __m256 t_min, __m256 limit,
                                                    __m256& t_enter) {
  __m256 enter = t_min, exit = _mm256_set1_ps(INFINITY);
  for (int a = 0; a < 3; ++a) {
    __m256 t_near = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(bound(p.near[a], a)), p.origin_near[a]), p.inv[a]);
    __m256 t_far = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(bound(1 - p.near[a], a)), p.origin_far[a]), p.inv[a]);
    enter = _mm256_max_ps(t_near, enter);  // as boxes8: a NaN distance leaves enter as it was
    exit = _mm256_min_ps(t_far, exit);
  }
  exit = _mm256_mul_ps(exit, _mm256_set1_ps(kWiden));
  t_enter = enter;
  return _mm256_movemask_ps(
      _mm256_and_ps(_mm256_cmp_ps(enter, exit, _CMP_LE_OQ), _mm256_cmp_ps(enter, limit, _CMP_LE_OQ)));
}

// A child to walk with the rays that enter it, and where each enters.
struct alignas(32) PacketEntry {
  __m256 t_enter;
  int32_t node;
  int rays;
};

// What a walk keeps per ray: its closest hit so far, its box limit, its watertight set-up.
struct PacketState {
  PrimitiveHit best[RayPacket::kSize];
  int found = 0;  // bit per ray
  alignas(32) float limit[RayPacket::kSize];
  std::optional<WatertightRay> wray[RayPacket::kSize];  // made at the ray's first leaf
};

// Step P3 at an inner node: the children the active rays enter, nearest first in hit[]; returns how many.
__attribute__((target("avx2"))) int enter_children(const WideBvh& bvh, const WideBvh::Node& n, const SlabPacket& p,
                                                   __m256 t_min, __m256 limit, int rays, PacketEntry* hit) {
  int count = 0;
  float key[WideBvh::kWidth];
  for (int c = 0; c < WideBvh::kWidth && n.child[c] != WideBvh::kEmpty; ++c) {  // empty lanes come last
    __m256 t_enter;
    auto bound = [&](int b, int a) { return n.bounds[b][a][c]; };
    const int in = box_rays(bound, p, t_min, limit, t_enter) & rays;
    if (!in) continue;
    prefetch_child(bvh, n.child[c]);
    alignas(32) float t[RayPacket::kSize];
    _mm256_store_ps(t, t_enter);
    const float k = t[__builtin_ctz(unsigned(in))];
    int j = count++;  // insertion by the first ray's entry distance: near to far
    for (; j > 0 && key[j - 1] > k; --j) {
      key[j] = key[j - 1];
      hit[j] = hit[j - 1];
    }
    key[j] = k;
    hit[j] = {t_enter, n.child[c], in};
  }
  return count;
}

// Step P4: a leaf for each active ray.
__attribute__((target("avx2"))) void packet_leaf(const Scene& scene, const WideBvh::Leaf& leaf, const RayPacket& packet,
                                                 int rays, PacketState& s) {
  for (int m = rays; m; m &= m - 1) {
    const int r = __builtin_ctz(unsigned(m));
    if (!s.wray[r]) s.wray[r].emplace(packet.ray[r]);
    bool found = s.found >> r & 1;
    leaf_closest(scene, leaf, packet.ray[r], *s.wray[r], packet.t_min[r], packet.t_max[r], s.best[r], found);
    if (found) {
      s.found |= 1 << r;
      s.limit[r] = box_limit(s.best[r].t);
    }
  }
}

__attribute__((target("avx2"))) void closest_packet_avx2(const Scene& scene, const WideBvh& bvh,
                                                         const RayPacket& packet, int rays,
                                                         std::optional<PrimitiveHit>* hits, Counters& counters) {
  SlabPacket p;
  if (!make_slab_packet(packet, rays, p)) {  // mixed signs: ray by ray
    for (int m = rays; m; m &= m - 1) {
      const int r = __builtin_ctz(unsigned(m));
      hits[r] = bvh.closest(packet.ray[r], packet.t_min[r], packet.t_max[r], counters);
    }
    return;
  }
  alignas(32) float t_min[RayPacket::kSize], limit[RayPacket::kSize];
  for (int r = 0; r < RayPacket::kSize; ++r) {
    const bool in = rays >> r & 1;
    t_min[r] = in ? round_down(packet.t_min[r]) : 0.0f;
    limit[r] = in ? box_limit(packet.t_max[r]) : -INFINITY;  // a ray not in the packet enters no box
  }
  const __m256 t_min8 = _mm256_load_ps(t_min);
  __m256 limit8 = _mm256_load_ps(limit), t_enter;
  // Step P1b: the whole scene's box first (every child box is inside it, and the test is monotone in the
  // bounds): a packet that misses it, as most do around a small mesh, is done after one box, not eight.
  const Bounds& box = bvh.bounds();
  auto bound = [&](int b, int a) { return b ? box.hi[a] : box.lo[a]; };
  const int in_scene = box_rays(bound, p, t_min8, limit8, t_enter) & rays;
  for (int m = rays & ~in_scene; m; m &= m - 1) hits[__builtin_ctz(unsigned(m))] = std::nullopt;
  counters.bvh_nodes_visited += uint64_t(__builtin_popcount(unsigned(rays & ~in_scene)));  // as the root's visit
  if (!in_scene) return;
  rays = in_scene;
  PacketState s;
  for (int r = 0; r < RayPacket::kSize; ++r) {
    s.limit[r] = limit[r];
    s.best[r].t = rays >> r & 1 ? packet.t_max[r] : 0;
  }
  uint64_t visited = 0, tests = 0;
  PacketEntry stack[kStack];
  int top = 0;
  int32_t node = 0;
  int active = rays;
  while (true) {
    visited += uint64_t(__builtin_popcount(unsigned(active)));
    if (node >= 0) {
      PacketEntry hit[WideBvh::kWidth];
      const int count = enter_children(bvh, bvh.nodes()[size_t(node)], p, t_min8, limit8, active, hit);
      if (count > 0) {
        for (int j = count - 1; j > 0; --j) stack[top++] = hit[j];
        node = hit[0].node;
        active = hit[0].rays;
        continue;
      }
    } else {
      const WideBvh::Leaf& leaf = bvh.leaves()[size_t(~node)];
      tests += uint64_t(leaf.count) * uint64_t(__builtin_popcount(unsigned(active)));
      packet_leaf(scene, leaf, packet, active, s);
      limit8 = _mm256_load_ps(s.limit);
    }
    // Back up the stack: each stacked child keeps the rays whose closest hit is not nearer than its box.
    active = 0;
    while (top > 0 && !active) {
      const PacketEntry& e = stack[--top];
      active = e.rays & _mm256_movemask_ps(_mm256_cmp_ps(e.t_enter, limit8, _CMP_LE_OQ));
      node = e.node;
    }
    if (!active) break;
  }
  counters.bvh_nodes_visited += visited;
  counters.intersection_tests += tests;
  for (int m = rays; m; m &= m - 1) {
    const int r = __builtin_ctz(unsigned(m));
    hits[r] = (s.found >> r & 1) ? std::optional<PrimitiveHit>(s.best[r]) : std::nullopt;
  }
}

}  // namespace

void WideBvh::closest_packet(const RayPacket& packet, int rays, std::optional<PrimitiveHit>* hits,
                             Counters& counters) const {
  closest_packet_avx2(scene_, *this, packet, rays, hits, counters);
}

}  // namespace rastray::raytrace

#else

namespace rastray::raytrace {
void WideBvh::closest_packet(const RayPacket&, int, std::optional<PrimitiveHit>*, Counters&) const {}
}  // namespace rastray::raytrace

#endif
