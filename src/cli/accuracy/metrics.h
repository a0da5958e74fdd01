// Error of one frame against the reference frames of `rastray accuracy`.
#pragma once
#include <nlohmann/json.hpp>

#include "common/image/framebuffer.h"

namespace rastray::cli {

struct AccuracyMetrics {
  uint64_t coverage_mismatch = 0, prim_mismatch = 0;
  double depth_rel_mean = 0, depth_rel_max = 0;
  double depth_ulps_mean = 0, depth_ulps_max = 0;  // in float ulps of the reference depth
  double psnr = 0;  // colour against the many-sample reference, dB
  uint64_t shadow_darker = 0;  // same surface, darker than the reference: acne or a shadow too big
  uint64_t shadow_brighter = 0;  // same surface, brighter: a light leak or a detached ("peter-panning") shadow
};

// `exact` gives coverage, ids and depth (pixel centres); `colour_reference` the colour.
AccuracyMetrics measure(const FrameBuffer& frame, const FrameBuffer& exact, const FrameBuffer& colour_reference);
nlohmann::json to_json(const AccuracyMetrics& m);

}  // namespace rastray::cli
