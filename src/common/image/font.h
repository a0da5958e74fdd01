// Bitmap text (stb_easy_font) drawn into an Image8, scaled by an integer factor.
#pragma once
#include <glm/glm.hpp>
#include <string>

#include "common/image/image_io.h"

namespace rastray {

// Size in pixels of the text's box at `scale` (ASCII; '\n' starts a new line, 12 units apart).
int text_width(const std::string& text, int scale = 1);
int text_height(const std::string& text, int scale = 1);

// Draws `text` with the top-left of its box at (x, y), clipped to the image.
// Characters outside printable ASCII are drawn as '?'.
void draw_text(Image8& image, int x, int y, const std::string& text, glm::u8vec3 color, int scale = 1);

}  // namespace rastray
