// While stepping, which pixels a loop has drawn: a raycaster those before its cursor in scan order (a pixel's
// colour, depth and shadow come with its last test); a rasterizer those some triangle has covered so far
// (the others may still be covered by a later one). Once a loop is done, every pixel. The panels show the
// others as "not yet drawn" (a checker of two dark slate tones) and the diff compares only the pixels both
// loops have drawn, so that a pixel not reached yet never counts as a disagreement.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"
#include "common/step/loop_cursor.h"

namespace rastray::viewer {

inline constexpr glm::u8vec3 kNotDrawnColour{64, 60, 88};  // the checker's two tones: this and
inline constexpr glm::u8vec3 kNotDrawnColour2{86, 82, 112};  // a lighter one, alternating per frame pixel

// 1 where `cursor` has drawn the pixel (the cursor's frame's size).
std::vector<uint8_t> drawn_pixels(const LoopCursor& cursor);
// Per pixel, 1 where both have drawn it.
std::vector<uint8_t> drawn_by_both(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);
// The pixels of `frame` marked in `keep`, in scan order, as a frame one row high: diff() of two such frames
// counts exactly the kept pixels.
FrameBuffer kept_pixels(const FrameBuffer& frame, const std::vector<uint8_t>& keep);
// Paints the pixels not marked in `drawn` as "not yet drawn".
void paint_not_drawn(Image8& image, const std::vector<uint8_t>& drawn);

}  // namespace rastray::viewer
