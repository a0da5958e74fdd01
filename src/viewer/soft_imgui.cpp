#include "viewer/soft_imgui.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>

namespace rastray::viewer {

namespace {
// One triangle: edge functions at pixel centres (either winding), colour and uv interpolated by the
// barycentrics, the atlas sampled at the nearest texel, blended over the target.
void draw_triangle(const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& c, const ImVec4& clip,
                   const AlphaTexture& font, Image8& target) {
  const double area = double(b.pos.x - a.pos.x) * (c.pos.y - a.pos.y) - double(b.pos.y - a.pos.y) * (c.pos.x - a.pos.x);
  if (area == 0) return;
  const int x0 = std::max(int(std::floor(std::max(std::min({a.pos.x, b.pos.x, c.pos.x}), clip.x))), 0);
  const int y0 = std::max(int(std::floor(std::max(std::min({a.pos.y, b.pos.y, c.pos.y}), clip.y))), 0);
  const int x1 = std::min(int(std::ceil(std::min(std::max({a.pos.x, b.pos.x, c.pos.x}), clip.z))), target.width);
  const int y1 = std::min(int(std::ceil(std::min(std::max({a.pos.y, b.pos.y, c.pos.y}), clip.w))), target.height);
  auto edge = [](const ImDrawVert& p, const ImDrawVert& q, double x, double y) {
    return (q.pos.x - p.pos.x) * (y - p.pos.y) - (q.pos.y - p.pos.y) * (x - p.pos.x);
  };
  auto channel = [](ImU32 col, int shift) { return double((col >> shift) & 0xFF); };
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      // Barycentric weights of a, b, c (positive inside for either winding once divided by the area).
      double wa = edge(b, c, px, py) / area, wb = edge(c, a, px, py) / area, wc = edge(a, b, px, py) / area;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double u = wa * a.uv.x + wb * b.uv.x + wc * c.uv.x, v = wa * a.uv.y + wb * b.uv.y + wc * c.uv.y;
      const int tx = std::clamp(int(u * font.width), 0, font.width - 1);
      const int ty = std::clamp(int(v * font.height), 0, font.height - 1);
      const double tex = font.alpha[size_t(ty) * font.width + tx] / 255.0;
      auto mix = [&](int shift) { return wa * channel(a.col, shift) + wb * channel(b.col, shift) + wc * channel(c.col, shift); };
      const double alpha = mix(IM_COL32_A_SHIFT) / 255.0 * tex;
      if (alpha <= 0) continue;
      const size_t o = target.offset(x, y);
      const int shifts[3] = {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT};
      for (int k = 0; k < 3; ++k)
        target.rgb[o + k] = uint8_t(std::lround(std::clamp(mix(shifts[k]) * alpha + target.rgb[o + k] * (1 - alpha), 0.0, 255.0)));
    }
}
}  // namespace

void rasterize_draw_data(const ImDrawData& data, const AlphaTexture& font, Image8& target) {
  const ImVec2 origin = data.DisplayPos;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback) continue;  // none in the pages drawn headless
      const ImVec4 clip(cmd.ClipRect.x - origin.x, cmd.ClipRect.y - origin.y, cmd.ClipRect.z - origin.x,
                        cmd.ClipRect.w - origin.y);
      for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
        ImDrawVert v[3];
        for (int k = 0; k < 3; ++k) {
          v[k] = list.VtxBuffer[int(cmd.VtxOffset + list.IdxBuffer[int(cmd.IdxOffset + i + unsigned(k))])];
          v[k].pos.x -= origin.x;
          v[k].pos.y -= origin.y;
        }
        draw_triangle(v[0], v[1], v[2], clip, font, target);
      }
    }
  }
}

}  // namespace rastray::viewer
