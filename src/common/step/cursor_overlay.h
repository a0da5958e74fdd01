// A cursor's state drawn for a class: the frame so far with the current triangle (or BVH node box) outlined,
// the pixels it tests boxed, and the current pixel marked; and a one-line caption.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/image/image_io.h"
#include "common/step/loop_cursor.h"

namespace rastray {

// The frame so far in sRGB, each pixel a zoom x zoom block, with the overlay on top.
Image8 cursor_image(const LoopCursor& cursor, int zoom = 1);
// Where the loop is, in a line: "raster: tri 12/4.1k (3,4) z pass, 1.2k tests". With max_width > 0 the
// least telling parts are left out until the text is at most that many pixels wide (font scale 1).
std::string cursor_caption(const LoopCursor& cursor, int max_width = 0);
// The overlay's colours (a GIF keeps them exact).
std::vector<glm::u8vec3> overlay_colors();

}  // namespace rastray
