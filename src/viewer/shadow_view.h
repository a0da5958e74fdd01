// The diff panel's shadow mode: per pixel, is the surface lit or in shadow on each side, and where do the
// two loops decide otherwise (FrameBuffer::shadowed). Drawn on the CPU, in the sides' own colours.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"

namespace rastray::viewer {

inline constexpr glm::u8vec3 kShadowLitBoth{150, 150, 150};  // lit on both sides (grey: they agree)
inline constexpr glm::u8vec3 kShadowBoth{55, 55, 60};  // in shadow on both sides
inline constexpr glm::u8vec3 kShadowLeftOnly{255, 165, 40};  // in shadow on the left only (the left's colour)
inline constexpr glm::u8vec3 kShadowRightOnly{90, 200, 255};  // on the right only (the right's colour)
inline constexpr glm::u8vec3 kShadowOtherLights{255, 255, 255};  // both shadowed, by different lights
inline constexpr glm::u8vec3 kShadowNothing{20, 20, 24};  // no surface, or another one on each side

struct ShadowCounts {
  uint64_t lit_both = 0, shadow_both = 0, left_only = 0, right_only = 0, other_lights = 0;
  bool known = true;  // false: a side records no shadows (gl)
};

// The shadow diff of a and b (the same size), and its counts. Pixels where the sides see different
// surfaces are left dark: their shadows are not the same question.
Image8 shadow_diff_image(const FrameBuffer& a, const FrameBuffer& b, ShadowCounts& counts);

}  // namespace rastray::viewer
