// The sRGB transfer function (IEC 61966-2-1): linear colour to the 8-bit values a PNG holds, and back.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"

namespace rastray {

// Linear [0,1] -> 8-bit sRGB (IEC 61966-2-1 transfer function, clamped, rounded; NaN -> 0).
uint8_t srgb_encode(float linear);
// 8-bit sRGB -> linear [0,1] (inverse transfer function).
float srgb_decode(uint8_t encoded);

Image8 encode_srgb(int width, int height, std::span<const glm::vec3> linear_rgb);
Image8 encode_srgb(const FrameBuffer& fb);

}  // namespace rastray
