// The watertight ray-triangle test (Woop, Benthin & Wald, JCGT 2013) on four triangles at once, in double,
// with AVX: every lane does the operations of geometry::ray_triangle_watertight<double> in the same order
// (sub, mul, sub; no FMA: the build has -ffp-contract=off), so a lane's numbers are the scalar test's bits.
// Lanes where an edge value is within its rounding bound of zero (the scalar test then decides that edge
// exactly, and breaks exact ties) are left to the scalar test: such lanes are flagged.
// Include only from code compiled for x86 and call only from functions with target("avx2").
#pragma once
#include <immintrin.h>
#include <utility>

#include "common/geometry/ray.h"
#include "common/geometry/ray_triangle.h"
#include "raytrace/wide_bvh.h"

namespace rastray::raytrace {

// The per-ray part of the watertight test, computed once per ray exactly as the scalar test computes it.
struct WatertightRay {
  int kx = 0, ky = 1, kz = 2;  // the axis where the direction is largest becomes z
  double sx = 0, sy = 0, sz = 1;  // shear: the ray becomes +z through the origin
  glm::dvec3 origin{0};

  explicit WatertightRay(const geometry::Ray& ray) : origin(ray.origin) {
    const glm::dvec3& d = ray.dir;
    glm::dvec3 ad = glm::abs(d);
    kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0) std::swap(kx, ky);  // keep the winding
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0 / d[kz];
  }
};

// The four lanes' results: which lanes hit within (t_min, t_max), which need the scalar test (a zero edge
// value), and what the hit computation needs: the scaled distance, the determinant and two edge values.
struct LaneResults {
  int hit = 0;  // bit per lane
  int tie = 0;  // bit per lane: an edge value within its rounding bound of zero (left to the scalar test)
  alignas(32) double t_scaled[4], det[4], v[4], w[4];
};

// Lanes where |e| <= kShearedEdgeBound (Mx_q My_r + My_q Mx_r), edge e running from vertex q to vertex r.
__attribute__((target("avx2"))) inline __m256d edge_near_zero(__m256d e, const __m256d mx[3], const __m256d my[3], int q,
                                                              int r) {
  const __m256d sign_bit = _mm256_set1_pd(-0.0), edge_bound = _mm256_set1_pd(geometry::kShearedEdgeBound);
  __m256d bound = _mm256_mul_pd(edge_bound, _mm256_add_pd(_mm256_mul_pd(mx[q], my[r]), _mm256_mul_pd(my[q], mx[r])));
  return _mm256_cmp_pd(_mm256_andnot_pd(sign_bit, e), bound, _CMP_LE_OQ);
}

__attribute__((target("avx2"))) inline void watertight4(const WideBvh::Leaf& leaf, const WatertightRay& r, double t_min,
                                                        double t_max, LaneResults& out) {
  const __m256d zero = _mm256_setzero_pd(), sign_bit = _mm256_set1_pd(-0.0);
  const __m256d sx = _mm256_set1_pd(r.sx), sy = _mm256_set1_pd(r.sy), sz = _mm256_set1_pd(r.sz);
  const __m256d ox = _mm256_set1_pd(r.origin[r.kx]), oy = _mm256_set1_pd(r.origin[r.ky]),
                oz = _mm256_set1_pd(r.origin[r.kz]);
  // Vertex k relative to the origin (a = p0 - o), then sheared: x - sx z, y - sy z. Float to double is exact.
  // mx, my: each sheared coordinate's magnitude before cancellation (|x| + |sx z|), for the edges' bounds.
  __m256d vx[3], vy[3], vz[3], mx[3], my[3];
  for (int k = 0; k < 3; ++k) {
    __m256d px = _mm256_sub_pd(_mm256_cvtps_pd(_mm_load_ps(leaf.p[k][r.kx])), ox);
    __m256d py = _mm256_sub_pd(_mm256_cvtps_pd(_mm_load_ps(leaf.p[k][r.ky])), oy);
    vz[k] = _mm256_sub_pd(_mm256_cvtps_pd(_mm_load_ps(leaf.p[k][r.kz])), oz);
    __m256d shx = _mm256_mul_pd(sx, vz[k]), shy = _mm256_mul_pd(sy, vz[k]);
    vx[k] = _mm256_sub_pd(px, shx);
    vy[k] = _mm256_sub_pd(py, shy);
    mx[k] = _mm256_add_pd(_mm256_andnot_pd(sign_bit, px), _mm256_andnot_pd(sign_bit, shx));
    my[k] = _mm256_add_pd(_mm256_andnot_pd(sign_bit, py), _mm256_andnot_pd(sign_bit, shy));
  }
  // Edge functions: u = cx by - cy bx (edge BC), v = ax cy - ay cx (CA), w = bx ay - by ax (AB).
  __m256d u = _mm256_sub_pd(_mm256_mul_pd(vx[2], vy[1]), _mm256_mul_pd(vy[2], vx[1]));
  __m256d v = _mm256_sub_pd(_mm256_mul_pd(vx[0], vy[2]), _mm256_mul_pd(vy[0], vx[2]));
  __m256d w = _mm256_sub_pd(_mm256_mul_pd(vx[1], vy[0]), _mm256_mul_pd(vy[1], vx[0]));
  // Mixed signs: the ray passes outside an edge (ordered comparisons: NaN is neither sign, as in scalar).
  __m256d negative = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(u, zero, _CMP_LT_OQ), _mm256_cmp_pd(v, zero, _CMP_LT_OQ)),
                                  _mm256_cmp_pd(w, zero, _CMP_LT_OQ));
  __m256d positive = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(u, zero, _CMP_GT_OQ), _mm256_cmp_pd(v, zero, _CMP_GT_OQ)),
                                  _mm256_cmp_pd(w, zero, _CMP_GT_OQ));
  __m256d det = _mm256_add_pd(_mm256_add_pd(u, v), w);
  __m256d rejected = _mm256_or_pd(_mm256_and_pd(negative, positive), _mm256_cmp_pd(det, zero, _CMP_EQ_OQ));
  // |edge| <= bound (ray_triangle.cpp, kShearedEdgeBound): the scalar test decides it exactly.
  __m256d edge_zero = _mm256_or_pd(_mm256_or_pd(edge_near_zero(u, mx, my, 2, 1), edge_near_zero(v, mx, my, 0, 2)),
                                   edge_near_zero(w, mx, my, 1, 0));
  // Scaled distance T = u az + v bz + w cz (az = sz a_z), compared with t times |det|: no division yet.
  __m256d t_scaled = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(u, _mm256_mul_pd(sz, vz[0])), _mm256_mul_pd(v, _mm256_mul_pd(sz, vz[1]))),
      _mm256_mul_pd(w, _mm256_mul_pd(sz, vz[2])));
  __m256d abs_det = _mm256_andnot_pd(sign_bit, det);
  __m256d signed_t = _mm256_xor_pd(t_scaled, _mm256_and_pd(det, sign_bit));  // det < 0 ? -T : T
  __m256d in_range = _mm256_and_pd(_mm256_cmp_pd(signed_t, _mm256_mul_pd(_mm256_set1_pd(t_min), abs_det), _CMP_GT_OQ),
                                   _mm256_cmp_pd(signed_t, _mm256_mul_pd(_mm256_set1_pd(t_max), abs_det), _CMP_LT_OQ));
  const int lanes = (1 << leaf.count) - 1;
  int not_rejected = ~_mm256_movemask_pd(rejected) & lanes;
  int zero_lanes = _mm256_movemask_pd(edge_zero);
  out.tie = zero_lanes & lanes;  // even where the rounded signs reject: the exact side may not
  out.hit = not_rejected & ~zero_lanes & _mm256_movemask_pd(in_range);
  _mm256_store_pd(out.t_scaled, t_scaled);
  _mm256_store_pd(out.det, det);
  _mm256_store_pd(out.v, v);
  _mm256_store_pd(out.w, w);
}

}  // namespace rastray::raytrace
