// The depth buffer's stored formats: what the depth test compares when the format is not the exact eye depth.
#pragma once
#include <algorithm>
#include <cmath>

#include "common/shading/render_options.h"

namespace rastray::raster {

// Window depth in [0, 1] of eye depth z for planes n, f, as a [0, 1] perspective projection gives it:
// z_w = f / (f - n) * (1 - n / z). Computed in double; the modelled error is the rounding to the stored format.
inline double window_depth(double z, double n, double f) { return f / (f - n) * (1.0 - n / z); }

// The stored key of eye depth z, smaller is closer (so one comparison serves every format):
//   Float         float(z_w): spacing 2^-24 near 1, where all of a far range lands;
//   ReversedFloat -float(1 - z_w) with 1 - z_w = n / (f - n) * (f / z - 1) computed directly (near 1, far 0):
//                 float's spacing shrinks toward 0 as 1 / z does, so precision follows the depth;
//   Int24         round(z_w * (2^24 - 1)): uniform steps in z_w, i.e. steps growing as z^2 / n in eye depth.
inline float depth_key(DepthFormat format, double z, double n, double f) {
  switch (format) {
    case DepthFormat::Float:
      return float(window_depth(z, n, f));
    case DepthFormat::ReversedFloat:
      return -float(n / (f - n) * (f / z - 1.0));
    case DepthFormat::Int24:
      return float(std::nearbyint(std::clamp(window_depth(z, n, f), 0.0, 1.0) * 16777215.0));
    case DepthFormat::EyeDouble:
      break;
  }
  return float(z);
}

}  // namespace rastray::raster
