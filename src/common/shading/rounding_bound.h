// Bounds on floating-point rounding: a result computed with n roundings in a row is within gamma(n) of the
// exact one, relatively (Higham, "Accuracy and Stability of Numerical Algorithms", 3.1). Used to offset a
// shadow ray's origin by no more than the hit point's own error (docs/stiff_cases.md, case 15).
#pragma once

namespace rastray {

inline constexpr double kDoubleRoundoff = 0x1p-53;  // u: half of double's spacing at 1
inline constexpr double kFloatRoundoff = 0x1p-24;  // u: half of float's spacing at 1

// gamma(n) = n u / (1 - n u): the relative error after n roundings of unit roundoff u (n u < 1).
constexpr double gamma(int n, double u = kDoubleRoundoff) { return n * u / (1 - n * u); }

}  // namespace rastray
