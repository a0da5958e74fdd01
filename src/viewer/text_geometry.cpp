#include "viewer/text_geometry.h"

#include <imgui.h>
#include <imgui_internal.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rastray::viewer {

namespace {
struct GlyphRef {
  const ImFont* font = nullptr;
  const ImFontGlyph* glyph = nullptr;
};

// One glyph found in the draw lists: its quad, its glyph, whether it was cut.
struct DrawnGlyph {
  ImVec2 origin;  // the pen position (the line's top-left for this glyph)
  float scale = 1;  // quad size over the glyph's own (a window font scale)
  GlyphRef ref;
  bool clipped = false;
};

// Glyphs by the top-left of their texture rectangle: a quad drawn whole has exactly these coordinates.
std::map<std::pair<float, float>, GlyphRef> glyph_index(const ImFontAtlas& atlas) {
  std::map<std::pair<float, float>, GlyphRef> index;
  for (const ImFont* font : atlas.Fonts)
    for (const ImFontGlyph& g : font->Glyphs)
      if (g.Visible) index[{g.U0, g.V0}] = {font, &g};
  return index;
}

// A quad whose texture rectangle lies inside a glyph's but is not all of it: the glyph, cut by a clip
// rectangle on the CPU (RenderTextClipped).
GlyphRef containing_glyph(const ImFontAtlas& atlas, ImVec2 uv0, ImVec2 uv1) {
  for (const ImFont* font : atlas.Fonts)
    for (const ImFontGlyph& g : font->Glyphs)
      if (g.Visible && uv0.x >= g.U0 && uv0.y >= g.V0 && uv1.x <= g.U1 && uv1.y <= g.V1) return {font, &g};
  return {};
}

void append_utf8(std::string& out, unsigned c) {
  char buf[5] = {};
  ImTextCharToUtf8(buf, c);
  out += buf;
}

std::vector<std::vector<DrawnGlyph>> glyphs_by_list(const ImDrawData& data, const ImFontAtlas& atlas) {
  const auto index = glyph_index(atlas);
  std::vector<std::vector<DrawnGlyph>> lists;
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList& list = *data.CmdLists[l];
    std::vector<DrawnGlyph> glyphs;
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback || cmd.TextureId != atlas.TexID) continue;
      const ImDrawIdx* idx = list.IdxBuffer.Data + cmd.IdxOffset;
      for (unsigned k = 0; k + 6 <= cmd.ElemCount; k += 6) {
        const unsigned i0 = idx[k];
        // PrimRectUV's two triangles: a b c, a c d.
        if (idx[k + 1] != i0 + 1 || idx[k + 2] != i0 + 2 || idx[k + 3] != i0 || idx[k + 4] != i0 + 2 ||
            idx[k + 5] != i0 + 3)
          continue;
        const ImDrawVert& a = list.VtxBuffer[int(cmd.VtxOffset + i0)];
        const ImDrawVert& c = list.VtxBuffer[int(cmd.VtxOffset + i0 + 2)];
        auto found = index.find({a.uv.x, a.uv.y});
        GlyphRef ref = found != index.end() ? found->second : GlyphRef{};
        bool cut = false;
        if (ref.glyph && (c.uv.x != ref.glyph->U1 || c.uv.y != ref.glyph->V1)) ref = {};
        if (!ref.glyph) {
          ref = containing_glyph(atlas, a.uv, c.uv);
          cut = ref.glyph != nullptr;
        }
        if (!ref.glyph) continue;
        const ImFontGlyph& g = *ref.glyph;
        DrawnGlyph d;
        d.ref = ref;
        const float gh = g.Y1 - g.Y0;
        d.scale = !cut && gh > 0 ? (c.pos.y - a.pos.y) / gh : 1;
        d.origin = cut ? a.pos : ImVec2(a.pos.x - g.X0 * d.scale, a.pos.y - g.Y0 * d.scale);
        const ImVec4& clip = cmd.ClipRect;
        const float slack = 0.5f;
        d.clipped = cut || a.pos.x < clip.x - slack || a.pos.y < clip.y - slack || c.pos.x > clip.z + slack ||
                    c.pos.y > clip.w + slack;
        glyphs.push_back(d);
      }
    }
    lists.push_back(std::move(glyphs));
  }
  return lists;
}

nlohmann::json box(float x, float y, float w, float h, ImVec2 fb) {
  return {{"x", std::lround(x * fb.x)},
          {"y", std::lround(y * fb.y)},
          {"width", std::lround(w * fb.x)},
          {"height", std::lround(h * fb.y)}};
}

// Consecutive glyphs of one font and size on one line, no further apart than a few spaces: one run.
nlohmann::json runs(const std::vector<std::vector<DrawnGlyph>>& lists, ImVec2 fb) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& glyphs : lists) {
    size_t i = 0;
    while (i < glyphs.size()) {
      const DrawnGlyph& first = glyphs[i];
      const ImFont& font = *first.ref.font;
      const float scale = first.scale, space = font.FallbackAdvanceX * scale;
      const ImFontGlyph* space_glyph = font.FindGlyphNoFallback(' ');
      const float space_w = (space_glyph ? space_glyph->AdvanceX : space) * scale;
      std::string text;
      float x0 = first.origin.x, end = first.origin.x;
      bool clipped = false;
      size_t j = i;
      for (; j < glyphs.size(); ++j) {
        const DrawnGlyph& g = glyphs[j];
        if (g.ref.font != first.ref.font || std::fabs(g.scale - scale) > 0.01f) break;
        if (std::fabs(g.origin.y - first.origin.y) > 0.5f) break;
        const float gap = g.origin.x - end;
        if (j > i && (gap < -0.5f || gap > 4 * space_w)) break;
        if (j > i && gap > 0.3f * space_w)
          for (int s = 0; s < std::max(1, int(std::lround(gap / space_w))); ++s) text += ' ';
        append_utf8(text, g.ref.glyph->Codepoint);
        end = g.origin.x + g.ref.glyph->AdvanceX * scale;
        clipped = clipped || g.clipped;
      }
      const float font_px = font.FontSize * scale;
      nlohmann::json r = box(x0, first.origin.y, end - x0, font_px, fb);
      r["font_px"] = font_px * fb.y;
      r["text"] = text;
      r["clipped"] = clipped;
      out.push_back(r);
      i = j;
    }
  }
  return out;
}

// Windows whose content is larger than their room (it scrolls, or is cut), and table columns whose content
// is wider than the column.
nlohmann::json overflow() {
  ImGuiContext& g = *GImGui;
  nlohmann::json windows = nlohmann::json::array(), tables = nlohmann::json::array();
  for (ImGuiWindow* w : g.Windows) {
    if (!w->Active || w->Hidden) continue;
    if (w->ScrollMax.x > 0.5f || w->ScrollMax.y > 0.5f)
      windows.push_back({{"name", w->Name}, {"scroll_max", {w->ScrollMax.x, w->ScrollMax.y}}});
  }
  for (int n = 0; n < g.Tables.GetMapSize(); ++n) {
    ImGuiTable* t = g.Tables.TryGetMapData(n);
    if (!t || t->LastFrameActive != g.FrameCount) continue;
    for (int c = 0; c < t->ColumnsCount; ++c) {
      const ImGuiTableColumn& col = t->Columns[c];
      if (col.IsEnabled && col.ContentMaxXUnfrozen > col.WorkMaxX + 1.0f)
        tables.push_back({{"table", t->ID}, {"column", c}, {"over_px", col.ContentMaxXUnfrozen - col.WorkMaxX}});
    }
  }
  return {{"windows", windows}, {"tables", tables}};
}
}  // namespace

nlohmann::json describe_text() {
  const ImDrawData* data = ImGui::GetDrawData();
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  if (!data || !atlas) return nullptr;
  const ImVec2 fb = data->FramebufferScale;
  nlohmann::json fonts = nlohmann::json::array();
  for (const ImFont* f : atlas->Fonts) fonts.push_back({{"name", f->GetDebugName()}, {"px", f->FontSize}});
  return {{"runs", runs(glyphs_by_list(*data, *atlas), fb)}, {"overflow", overflow()}, {"fonts", fonts}};
}

}  // namespace rastray::viewer
