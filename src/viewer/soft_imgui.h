// Dear ImGui's draw data rasterized on the CPU into an 8-bit image: what the OpenGL 3 backend would draw
// (textured, vertex-coloured triangles blended "source over", clipped per command), for pages drawn
// without a window (`rastray lesson` renders the lab's and the playground's pages headless). The only
// texture is the font atlas, read as alpha (white text, and ImGui's white pixel for filled shapes).
#pragma once
#include <cstdint>
#include <vector>

#include "common/image/image8.h"

struct ImDrawData;

namespace rastray::viewer {

struct AlphaTexture {
  int width = 0, height = 0;
  const uint8_t* alpha = nullptr;  // width * height bytes (ImFontAtlas::GetTexDataAsAlpha8)
};

// Draws `data` over `target` (its size is the display's).
void rasterize_draw_data(const ImDrawData& data, const AlphaTexture& font, Image8& target);

}  // namespace rastray::viewer
