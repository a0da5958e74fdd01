// side_by_side's captions fit at every size: their text lies inside the image and inside its own column.
#include <gtest/gtest.h>

#include "common/image/compose.h"
#include "common/image/font.h"
#include "common/image/heatmap.h"

namespace rastray {
namespace {

// The panels compare's side_by_side.png has, at one frame size, with its longest renderer names.
std::vector<std::pair<std::string, glm::ivec2>> compare_panels(int w, int h) {
  const Image8 heat = with_colorbar(Image8(w, h), 1.0, {0, -1, "raster-naive", "raytrace-naive"});
  return {{"left: raster-naive", {w, h}},
          {"right: raytrace-naive", {w, h}},
          {"depth difference (left - right)", {heat.width, heat.height}}};
}

TEST(ComposeSideBySide, CaptionsLieInsideTheImageAtEverySize) {
  for (glm::ivec2 size : {glm::ivec2(64, 48), glm::ivec2(160, 120), glm::ivec2(1024, 768), glm::ivec2(8, 6)}) {
    const auto panels = compare_panels(size.x, size.y);
    const SideBySideLayout layout = side_by_side_layout(panels);
    ASSERT_EQ(layout.panels.size(), panels.size());
    for (size_t i = 0; i < panels.size(); ++i) {
      const PanelPlace& p = layout.panels[i];
      SCOPED_TRACE(panels[i].first + " at " + std::to_string(size.x) + "x" + std::to_string(size.y));
      // The text inside the band, inside its column (so a neighbour never covers it), inside the image.
      EXPECT_GE(p.text_x, p.column_x);
      EXPECT_LE(p.text_x + p.text_width, p.column_x + p.column_width);
      EXPECT_GE(p.text_y, 0);
      EXPECT_LE(p.text_y + p.text_height, layout.band_height);
      EXPECT_LE(p.column_x + p.column_width, layout.width);
      // Every word of the caption is there, none cut.
      std::string all;
      for (const std::string& l : p.lines) all += (all.empty() ? "" : " ") + l;
      EXPECT_EQ(all, panels[i].first);
      for (const std::string& l : p.lines) EXPECT_LE(text_width(l, p.font_scale), p.text_width);
      // The image whole in its column, under the band.
      EXPECT_GE(p.image_x, p.column_x);
      EXPECT_LE(p.image_x + panels[i].second.x, p.column_x + p.column_width);
      EXPECT_EQ(p.image_y, layout.band_height);
      EXPECT_LE(p.image_y + panels[i].second.y, layout.height);
    }
    for (size_t i = 1; i < panels.size(); ++i)
      EXPECT_GT(layout.panels[i].column_x, layout.panels[i - 1].column_x + layout.panels[i - 1].column_width);
  }
}

// At 64x48 the caption that used to read "right: raytr" wraps onto two lines; at 1024x768 it is one line at
// the full font scale.
TEST(ComposeSideBySide, ANarrowPanelWrapsItsCaptionAWideOneDoesNot) {
  const SideBySideLayout small = side_by_side_layout(compare_panels(64, 48));
  EXPECT_GT(small.panels[1].lines.size(), 1u);
  const SideBySideLayout large = side_by_side_layout(compare_panels(1024, 768));
  EXPECT_EQ(large.panels[1].lines.size(), 1u);
  EXPECT_EQ(large.panels[1].font_scale, 3);
}

// What is drawn is what the layout says: every white caption pixel lies in some caption's text extent.
TEST(ComposeSideBySide, DrawnCaptionPixelsStayInTheirExtent) {
  const std::vector<std::pair<std::string, Image8>> panels = {{"left: raster-naive", Image8(64, 48)},
                                                              {"right: raytrace-naive", Image8(64, 48)}};
  const Image8 out = side_by_side(panels);
  const SideBySideLayout layout = side_by_side_layout({{panels[0].first, {64, 48}}, {panels[1].first, {64, 48}}});
  ASSERT_EQ(out.width, layout.width);
  int white = 0;
  for (int y = 0; y < layout.band_height; ++y)
    for (int x = 0; x < out.width; ++x) {
      if (out.get(x, y) != glm::u8vec3(255)) continue;
      ++white;
      bool inside = false;
      for (const PanelPlace& p : layout.panels)
        inside |= x >= p.text_x && x < p.text_x + p.text_width && y >= p.text_y && y < p.text_y + p.text_height;
      EXPECT_TRUE(inside) << x << "," << y;
    }
  EXPECT_GT(white, 50);
}

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

// step's frames: ClipToPanel keeps the picture's size whatever the caption (a GIF's frames must agree).
TEST(ComposeSideBySide, ClipToPanelKeepsTheSizeForAnyCaption) {
  const SideBySideLayout a = side_by_side_layout({{"raytrace: px 1/1200", {40, 30}}}, CaptionFit::ClipToPanel);
  const SideBySideLayout b = side_by_side_layout({{"raytrace: done, 12k tests", {40, 30}}}, CaptionFit::ClipToPanel);
  EXPECT_EQ(a.width, 40);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.panels[0].lines.size(), 1u);
}

}  // namespace
}  // namespace rastray
