// What the frame's text looks like on screen, read back from ImGui's draw data after the frame is rendered:
// every run of text drawn (a line of glyphs of one font and size: its rectangle, its font's pixel height, its
// characters, whether its clip rectangle cut a glyph of it), and every window and table column whose content
// does not fit it (ImGui skips what lies outside a clip rectangle altogether, so that is how a line cut off
// at the bottom or the right shows). Every text the viewer draws goes through the font atlas, so nothing is
// left out: a test checks the geometry, not the pixels.
#pragma once
#include <nlohmann/json.hpp>

namespace rastray::viewer {

// Call after ImGui::Render(), before the next frame begins. Rectangles in framebuffer pixels.
// {"runs": [{x, y, width, height, font_px, text, clipped}], "overflow": {"windows": [...], "tables": [...]}}
nlohmann::json describe_text();

}  // namespace rastray::viewer
