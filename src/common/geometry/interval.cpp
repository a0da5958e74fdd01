#include "common/geometry/interval.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "common/geometry/expansion.h"

namespace rastray::geometry {

namespace {
// The smallest T not below the exact a - b (a >= b).
template <class T>
T difference_rounded_up(T a, T b) {
  double x, y;
  exact::two_diff(double(a), double(b), x, y);  // x + y == a - b exactly
  T r = T(x);
  if (double(r) < x || (double(r) == x && y > 0)) r = std::nextafter(r, std::numeric_limits<T>::infinity());
  return r;
}

// Sign of a + b + c + d, exact (a 4-term expansion).
int sign_of_sum(double a, double b, double c, double d) {
  double e[1] = {a}, h1[2], h2[3], h3[4];
  int n = exact::grow_expansion(1, e, b, h1);
  n = exact::grow_expansion(n, h1, c, h2);
  n = exact::grow_expansion(n, h2, d, h3);
  return exact::expansion_sign(n, h3);
}
}  // namespace

template <class T>
MidRadius<T> to_mid_radius(const Interval<T>& i) {
  T mid = std::midpoint(i.lo, i.hi);
  // Both halves, rounded up: [mid - rad, mid + rad] contains [lo, hi] whatever mid's rounding did.
  T rad = std::max(difference_rounded_up(i.hi, mid), difference_rounded_up(mid, i.lo));
  return {mid, rad};
}

template <class T>
bool intervals_overlap_mid_radius(const MidRadius<T>& a, const MidRadius<T>& b) {
  double ma = a.mid, mb = b.mid, ra = a.rad, rb = b.rad;
  double big = std::max({std::abs(ma), std::abs(mb), std::abs(ra), std::abs(rb)});
  if (big > 0x1p1020) {  // keep every partial sum of four terms finite; a power of two scales exactly
    ma *= 0x1p-3;
    mb *= 0x1p-3;
    ra *= 0x1p-3;
    rb *= 0x1p-3;
  }
  // |ma - mb| <= ra + rb  <=>  (ma - mb) - ra - rb <= 0  and  (mb - ma) - ra - rb <= 0.
  return sign_of_sum(ma, -mb, -ra, -rb) <= 0 && sign_of_sum(mb, -ma, -ra, -rb) <= 0;
}

template MidRadius<float> to_mid_radius<float>(const Interval<float>&);
template MidRadius<double> to_mid_radius<double>(const Interval<double>&);
template bool intervals_overlap_mid_radius<float>(const MidRadius<float>&, const MidRadius<float>&);
template bool intervals_overlap_mid_radius<double>(const MidRadius<double>&, const MidRadius<double>&);

}  // namespace rastray::geometry
