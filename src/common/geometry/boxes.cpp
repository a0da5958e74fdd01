#include "common/geometry/boxes.h"

#include <cmath>
#include <utility>

namespace rastray::geometry {

namespace {
constexpr double kEps = 0x1p-53;
constexpr double kGamma3 = 3 * kEps / (1 - 3 * kEps);  // pbrt's gamma(n) = n eps / (1 - n eps)
}  // namespace

bool point_in_box(const glm::dvec2& p, const Box2& b) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y;
}
bool point_in_box(const glm::dvec3& p, const Box3& b) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z && p.z <= b.hi.z;
}
bool boxes_overlap(const Box2& a, const Box2& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y;
}
bool boxes_overlap(const Box3& a, const Box3& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}

std::optional<SlabHit> ray_box(const Ray& ray, const glm::dvec3& inv_dir, const Box3& box, double t_min, double t_max) {
  double t0 = t_min, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    double o = ray.origin[i];
    if (std::isinf(inv_dir[i]) || std::isnan(inv_dir[i])) {
      // Parallel to this slab: no parameter constraint, only "is the origin between the planes".
      if (!(box.lo[i] <= o && o <= box.hi[i])) return std::nullopt;
      continue;
    }
    double t_near = (box.lo[i] - o) * inv_dir[i];  // each within gamma(3) relative of the exact value
    double t_far = (box.hi[i] - o) * inv_dir[i];
    if (t_near > t_far) std::swap(t_near, t_far);
    t_far += 2 * kGamma3 * std::abs(t_far);  // covers both ends' rounding: a true overlap stays one
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
    if (!(t0 <= t1)) return std::nullopt;
  }
  return SlabHit{t0, t1};
}

std::optional<SlabHit> ray_box(const Ray& ray, const Box3& box, double t_min, double t_max) {
  return ray_box(ray, 1.0 / ray.dir, box, t_min, t_max);
}

std::optional<SlabHit> ray_box_naive(const Ray& ray, const Box3& box, double t_min, double t_max) {
  double t0 = t_min, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    double inv = 1.0 / ray.dir[i];
    double t_near = (box.lo[i] - ray.origin[i]) * inv, t_far = (box.hi[i] - ray.origin[i]) * inv;
    if (t_near > t_far) std::swap(t_near, t_far);
    t0 = t_near > t0 ? t_near : t0;  // NaN (0 * inf) is skipped here...
    t1 = t_far < t1 ? t_far : t1;  // ...but with dir = -0 the other end is -inf: a false miss
    if (t0 > t1) return std::nullopt;  // no slack: rounding loses grazing hits
  }
  return SlabHit{t0, t1};
}

}  // namespace rastray::geometry
