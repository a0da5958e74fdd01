// 1D: point in interval and interval overlap, in lo/hi form and in midpoint/radius form.
// The lo/hi comparisons are exact. Midpoint/radius is derived data: to_mid_radius rounds the radius up
// so the derived interval always contains the original (touching pairs never turn disjoint), and the
// |m1 - m2| <= r1 + r2 test is decided exactly with expansion arithmetic (Shewchuk 1997), so neither
// rounding nor overflow (std::midpoint, never (a + b) / 2) changes its answer. docs/stiff_cases.md, cases 1 and 2.
#pragma once
#include <cmath>

namespace rastray::geometry {

// The closed interval [lo, hi], lo <= hi.
template <class T>
struct Interval {
  T lo, hi;
};

// The closed interval [mid - rad, mid + rad], rad >= 0.
template <class T>
struct MidRadius {
  T mid, rad;
};

// Is x inside the closed interval?
template <class T>
constexpr bool point_in_interval(T x, const Interval<T>& i) {
  return i.lo <= x && x <= i.hi;
}

// Do the closed intervals share a point? Two comparisons, exact.
template <class T>
constexpr bool intervals_overlap(const Interval<T>& a, const Interval<T>& b) {
  return a.lo <= b.hi && b.lo <= a.hi;
}

// Midpoint (std::midpoint: no overflow) and a radius rounded up, so the result contains i.
template <class T>
MidRadius<T> to_mid_radius(const Interval<T>& i);

// Is |a.mid - b.mid| <= a.rad + b.rad? Decided exactly: no rounding, no overflow. (For doubles of
// magnitude above 2^1020 the inputs are scaled by 2^-3 first; exact unless some other input is then
// below 2^-1019, i.e. the inputs span more than 2000 binary orders of magnitude.)
template <class T>
bool intervals_overlap_mid_radius(const MidRadius<T>& a, const MidRadius<T>& b);

// The textbook |m1 - m2| <= r1 + r2 in T, for comparison: rounding can turn touching pairs disjoint.
template <class T>
bool intervals_overlap_mid_radius_naive(const MidRadius<T>& a, const MidRadius<T>& b) {
  return std::abs(a.mid - b.mid) <= a.rad + b.rad;
}

}  // namespace rastray::geometry
