#include "common/image/font.h"

#include <algorithm>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace rastray {

namespace {

constexpr int kLinePitch = 12;  // stb_easy_font's line advance, in font units
constexpr int kGlyphHeight = 10;  // cap height 7 plus descenders, in font units

// stb_easy_font indexes its tables by (c - 32), so only printable ASCII and '\n' may reach it.
std::string printable(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c != '\n' && (c < 32 || c > 126)) c = '?';
  return out;
}

// One vertex of stb_easy_font's output: x, y, z as floats, then RGBA bytes.
struct FontVertex {
  float x, y, z;
  unsigned char rgba[4];
};
static_assert(sizeof(FontVertex) == 16);

}  // namespace

int text_width(const std::string& text, int scale) {
  std::string s = printable(text);
  return stb_easy_font_width(s.data()) * scale;
}

int text_height(const std::string& text, int scale) {
  int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
  return ((lines - 1) * kLinePitch + kGlyphHeight) * scale;
}

void draw_text(Image8& image, int x, int y, const std::string& text, glm::u8vec3 color, int scale) {
  std::string s = printable(text);
  std::vector<FontVertex> vertices(64 * (s.size() + 1));  // generous: a glyph has at most ~16 quads
  int quads = stb_easy_font_print(0, 0, s.data(), nullptr, vertices.data(), int(vertices.size() * sizeof(FontVertex)));
  for (int q = 0; q < quads; ++q) {
    const FontVertex* v = &vertices[size_t(q) * 4];
    // Each quad is an axis-aligned rectangle on integer font units: scale its corners.
    float x0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x}), x1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
    float y0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y}), y1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
    int px = x + int(x0) * scale, py = y + int(y0) * scale;
    image.fill_rect(px, py, int(x1 - x0) * scale, int(y1 - y0) * scale, color);
  }
}

}  // namespace rastray
