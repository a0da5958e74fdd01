#include "cli/accuracy/metrics.h"

#include <algorithm>
#include <cmath>

#include "common/image/image_io.h"
#include "compare/diff.h"

namespace rastray::cli {

AccuracyMetrics measure(const FrameBuffer& frame, const FrameBuffer& exact, const FrameBuffer& colour_reference) {
  AccuracyMetrics m;
  DiffReport d = diff(frame, exact);
  m.coverage_mismatch = d.coverage_mismatch;
  m.prim_mismatch = d.prim_mismatch;
  m.depth_rel_mean = d.depth_rel.mean;
  m.depth_rel_max = d.depth_rel.max;
  m.psnr = diff(frame, colour_reference).color.psnr;
  size_t same = 0;
  for (size_t i = 0; i < frame.prim.size(); ++i) {
    if (frame.prim[i] == kNoPrim || frame.prim[i] != exact.prim[i]) continue;
    // Depth error in units in the last place of the reference's float depth.
    float ref = exact.depth[i];
    double ulp = double(std::nextafter(ref, INFINITY)) - double(ref);
    double ulps = std::abs(double(frame.depth[i]) - double(ref)) / ulp;
    m.depth_ulps_mean += ulps;
    m.depth_ulps_max = std::max(m.depth_ulps_max, ulps);
    ++same;
    // Shadow disagreement: the same surface point, one 8-bit step apart or more in luminance... by 16 steps.
    auto luminance = [](const glm::vec3& c) { return srgb_encode(0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b); };
    int delta = int(luminance(frame.color[i])) - int(luminance(exact.color[i]));
    if (delta <= -16) ++m.shadow_darker;
    if (delta >= 16) ++m.shadow_brighter;
  }
  if (same > 0) m.depth_ulps_mean /= double(same);
  return m;
}

nlohmann::json to_json(const AccuracyMetrics& m) {
  return {{"coverage_mismatch", m.coverage_mismatch},
          {"prim_mismatch", m.prim_mismatch},
          {"depth_rel_mean", m.depth_rel_mean},
          {"depth_rel_max", m.depth_rel_max},
          {"depth_ulps_mean", m.depth_ulps_mean},
          {"depth_ulps_max", m.depth_ulps_max},
          {"psnr", std::isfinite(m.psnr) ? nlohmann::json(m.psnr) : nlohmann::json("inf")},
          {"shadow_darker", m.shadow_darker},
          {"shadow_brighter", m.shadow_brighter}};
}

}  // namespace rastray::cli
