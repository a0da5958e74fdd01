// What `rastray step` draws: the frame so far, zoomed, the current pixel ringed, the current triangle
// outlined (its edges where the triangle is), and nothing over the finished frame.
#include "common/image/font.h"
#include "common/step/cursor_overlay.h"
#include "step_test_util.h"

namespace rastray {
namespace {

using step_test::make_cursor;

TEST(StepOverlay, MarksPixelAndOutlinesTriangle) {
  Scene scene = step_test::sized(default_scene(), 64, 48);
  auto c = make_cursor("raster", scene, RenderOptions{});
  c->advance(StepUnit::Inner, 300);  // inside the floor's first triangle
  const int zoom = 4;
  Image8 image = cursor_image(*c, zoom);
  ASSERT_EQ(image.width, 64 * zoom);
  ASSERT_EQ(image.height, 48 * zoom);
  const glm::u8vec3 outline = overlay_colors()[0], marker = overlay_colors()[2];
  CursorPosition p = c->position();
  // The ring: two pixels clear of the zoomed pixel, which keeps its own colour.
  EXPECT_EQ(image.get(p.x * zoom - 2, p.y * zoom + 1), marker);
  EXPECT_EQ(image.get((p.x + 1) * zoom + 1, p.y * zoom + 1), marker);
  EXPECT_NE(image.get(p.x * zoom + 1, p.y * zoom + 1), marker);
  // The outline runs along the triangle's edges: every outline pixel is within a pixel of one.
  ASSERT_EQ(p.outline.size(), 3u);
  size_t outlined = 0, off_edge = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (image.get(x, y) != outline) continue;
      ++outlined;
      glm::dvec2 q((x + 0.5) / zoom, (y + 0.5) / zoom);
      double nearest = 1e9;
      for (const ScreenSegment& s : p.outline) {
        glm::dvec2 d = s.b - s.a;
        double t = glm::clamp(glm::dot(q - s.a, d) / glm::dot(d, d), 0.0, 1.0);
        nearest = std::min(nearest, glm::length(q - (s.a + t * d)));
      }
      off_edge += nearest > 1.0;
    }
  EXPECT_GT(outlined, 50u);
  EXPECT_EQ(off_edge, 0u);
}

TEST(StepOverlay, FinishedFrameIsBare) {
  Scene scene = step_test::sized(default_scene(), 32, 24);
  auto c = make_cursor("raytrace", scene, RenderOptions{});
  c->advance(StepUnit::End);
  Image8 image = cursor_image(*c, 2), bare = encode_srgb(c->frame());
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ASSERT_EQ(image.get(x, y), bare.get(x / 2, y / 2));
}

TEST(StepOverlay, CaptionFitsWhenAsked) {
  Scene scene = step_test::sized(default_scene(), 64, 48);
  for (const std::string& loop : step_test::kLoops) {
    auto c = make_cursor(loop, scene, RenderOptions{});
    c->advance(StepUnit::Outer, 5);
    c->advance(StepUnit::Inner, 3);
    std::string full = cursor_caption(*c), fitted = cursor_caption(*c, 120);
    EXPECT_EQ(full.rfind(loop + ":", 0), 0u) << full;
    // It fits, or it is down to the loop and its progress.
    EXPECT_TRUE(text_width(fitted) <= 120 || fitted.find(' ', fitted.find(' ') + 1) == fitted.rfind(' ')) << fitted;
    EXPECT_LT(fitted.size(), full.size()) << fitted;
    EXPECT_NE(full.find("tests"), std::string::npos) << full;
  }
}

}  // namespace
}  // namespace rastray
