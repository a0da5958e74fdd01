// The mismatch classes in words (mismatch_words.h), and their colours kept apart from depth_diff.png's.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "common/image/heatmap.h"
#include "common/image/srgb.h"
#include "compare/mismatch.h"
#include "compare/mismatch_words.h"

namespace rastray {
namespace {

TEST(MismatchWords, EveryClassHasAShortTitleAndOneLine) {
  std::set<std::string> titles;
  for (size_t c = 0; c < size_t(MismatchClass::Count); ++c) {
    const std::string title = mismatch_title(MismatchClass(c)), line = mismatch_explanation(MismatchClass(c));
    EXPECT_FALSE(title.empty()) << kMismatchNames[c];
    EXPECT_LE(title.size(), kMismatchTitleMax) << title;
    EXPECT_GT(line.size(), title.size()) << title;
    EXPECT_LE(line.size(), kMismatchExplanationMax) << line;
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;
    EXPECT_TRUE(titles.insert(title).second) << "two classes called " << title;
  }
  EXPECT_EQ(mismatch_title_and_name(MismatchClass::FillRuleEdge), "exact edge tie (fill_rule_edge)");
  // The machine names stay what summary.json has always said.
  EXPECT_STREQ(kMismatchNames[size_t(MismatchClass::FillRuleEdge)], "fill_rule_edge");
}

// CIE 1976 L*a*b* (D65) of an 8-bit sRGB colour, for the distances between colours below.
glm::dvec3 lab(glm::u8vec3 c) {
  auto f = [](double t) { return t > 216.0 / 24389 ? std::cbrt(t) : t * 24389 / 3132 + 4.0 / 29; };
  double r = srgb_decode(c.r), g = srgb_decode(c.g), b = srgb_decode(c.b);
  double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
  double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}
double delta_e(glm::u8vec3 a, glm::u8vec3 b) { return glm::length(lab(a) - lab(b)); }

// One colour, one meaning: no class colour is grey ("agree"), another class's colour, or a colour that
// depth_diff.png uses (its loud marks and every step of its red and blue ramps). 25 CIELAB units apart at
// least: about ten times a just-noticeable difference, so two colours are told apart beside a legend.
TEST(MismatchWords, ClassColoursDoNotMeanAnythingElse) {
  constexpr double kApart = 25;
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) {
    const glm::u8vec3 colour = mismatch_color(MismatchClass(c));
    const char* name = kMismatchNames[c];
    for (size_t o = c + 1; o < size_t(MismatchClass::Count); ++o)
      EXPECT_GE(delta_e(colour, mismatch_color(MismatchClass(o))), kApart) << name << " vs " << kMismatchNames[o];
    for (int g = 0; g <= 128; ++g) EXPECT_GE(delta_e(colour, glm::u8vec3(g)), kApart) << name << " vs grey " << g;
    for (glm::u8vec3 mark : {kHeatOnlyA, kHeatOnlyB, kHeatPrimMismatch, kHeatMissBoth})
      EXPECT_GE(delta_e(colour, mark), kApart) << name << " vs a depth_diff.png mark";
    for (int i = -100; i <= 100; ++i)
      EXPECT_GE(delta_e(colour, diverging_color(i / 100.0)), kApart) << name << " vs the depth ramp at " << i / 100.0;
  }
}

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

// The legend of mismatch_classes.png is never cut off: at every frame size the image is tall enough for all of
// its lines (at 64x48 the shadow and referee lines used to fall below the 200-row image), so the bottom rows are
// background only, and every class's title is there.
TEST(MismatchOverlay, TheLegendFitsAtEverySize) {
  for (glm::ivec2 size : {glm::ivec2(64, 48), glm::ivec2(160, 120), glm::ivec2(1024, 768)}) {
    FrameBuffer a(size.x, size.y);
    MismatchReport report;
    report.pixel.assign(size_t(size.x) * size.y, MismatchClass::None);
    report.count[size_t(MismatchClass::FloatTransform)] = 123456;  // the widest title with a wide count
    report.verdicts[1] = report.verdicts[2] = 987654;
    const Image8 img = mismatch_overlay(report, a);
    const int scale = std::max(1, size.y / 300);
    int text_rows_at_bottom = 0;
    for (int y = img.height - 2 * scale; y < img.height; ++y)
      for (int x = size.x; x < img.width; ++x) text_rows_at_bottom += img.get(x, y) != glm::u8vec3(32);
    EXPECT_EQ(text_rows_at_bottom, 0) << size.x << "x" << size.y;
    int right_column = 0;  // nor cut at the right: the last columns are background
    for (int y = 0; y < img.height; ++y)
      for (int x = img.width - 2 * scale; x < img.width; ++x) right_column += img.get(x, y) != glm::u8vec3(32);
    EXPECT_EQ(right_column, 0) << size.x << "x" << size.y;
  }
}

}  // namespace
}  // namespace rastray
