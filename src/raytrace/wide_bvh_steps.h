// The wide traversal's steps 3 to 5 (wide_bvh.h), shared by the single-ray traversal (wide_bvh.cpp) and the
// packet traversal (wide_bvh_packets.cpp): the conservative float slab test, the box limit and a leaf's
// closest-hit test. Include only from code compiled for x86; call only from functions with target("avx2").
#pragma once
#include <immintrin.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <optional>

#include "raytrace/watertight4.h"
#include "raytrace/wide_bvh.h"

namespace rastray::raytrace::wide_steps {

// pbrt's gamma(3) for float, and the widening 1 + 2 gamma(3) rounded up.
inline constexpr float kGamma3f = 3 * FLT_EPSILON / 2 / (1 - 3 * FLT_EPSILON / 2);
inline const float kWiden = std::nextafter(1.0f + 2 * kGamma3f, INFINITY);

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
inline constexpr int kStack = (WideBvh::kWidth - 1) * kBvhMaxDepth + 8;

// The traversal limit for boxes: the closest hit so far, rounded up to float and widened like the exits.
inline float box_limit(double t) { return round_up(t) * kWiden; }

// Step 5 inside the closest-hit traversal: a leaf's lanes in order, as the scalar loop would take them.
__attribute__((target("avx2"))) inline void leaf_closest(const Scene& scene, const WideBvh::Leaf& leaf,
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

}  // namespace rastray::raytrace::wide_steps
