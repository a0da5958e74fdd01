// One complete answer for every pixel of the frame, as the grade compares them: the exact truth, a
// hypothesis's re-rendering, or the student's own outputs -- primitive ids, the sRGB colour a PNG holds,
// eye depth and the blocked lights.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"

namespace rastray::cli::grade {

struct Rendition {
  int width = 0, height = 0;
  std::vector<uint32_t> prim;  // kNoPrim where nothing is hit
  Image8 srgb;  // what a PNG of it holds
  std::vector<float> depth;  // eye depth, +inf where nothing is hit
  std::vector<uint8_t> shadowed;  // bit l: light l blocked

  size_t pixels() const { return prim.size(); }
  glm::u8vec3 colour(size_t i) const { return {srgb.rgb[3 * i], srgb.rgb[3 * i + 1], srgb.rgb[3 * i + 2]}; }
};

// A renderer's frame as the grade compares it (its colour encoded to sRGB as a PNG would hold it).
Rendition rendition_of(const FrameBuffer& frame);
// Upside down: row y of the result is row height - 1 - y of r.
Rendition flipped_rows(const Rendition& r);
// The largest difference of one channel between two colours (0..255).
int colour_distance(glm::u8vec3 a, glm::u8vec3 b);

}  // namespace rastray::cli::grade
