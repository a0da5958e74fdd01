// The categorical overlay of the mismatch classes (mismatch.h): a colour per class, a legend, the verdicts.
#include <algorithm>
#include <string>

#include "common/image/font.h"
#include "common/image/srgb.h"
#include "compare/mismatch.h"
#include "compare/mismatch_words.h"

namespace rastray {

// One colour per class, none of them grey (grey is "agree" in every image) and none of depth_diff.png's colours
// (heatmap.h: magenta, yellow and cyan for coverage and primitive mismatches, the red and blue depth ramps), so a
// colour means one thing across compare's images (tests/compare/mismatch_colours_test.cpp holds them apart).
glm::u8vec3 mismatch_color(MismatchClass c) {
  switch (c) {
    case MismatchClass::FillRuleEdge:
      return {255, 150, 0};  // orange
    case MismatchClass::DepthTie:
      return {190, 255, 140};  // pale lime
    case MismatchClass::EdgeRounding:
      return {255, 170, 220};  // pink
    case MismatchClass::DepthRounding:
      return {160, 110, 255};  // violet
    case MismatchClass::DepthQuantization:
      return {0, 150, 140};  // teal
    case MismatchClass::FloatTransform:
      return {150, 100, 40};  // brown
    case MismatchClass::Clipping:
      return {255, 255, 255};  // white
    case MismatchClass::ShadowAcne:
      return {0, 175, 70};  // green
    case MismatchClass::LightLeak:
      return {255, 240, 170};  // cream
    case MismatchClass::ShadowEdge:
      return {150, 170, 0};  // olive
    case MismatchClass::Tessellation:
      return {110, 190, 255};  // sky blue
    case MismatchClass::RootFinding:
      return {0, 255, 0};  // bright green
    case MismatchClass::FloatArithmetic:
      return {70, 40, 10};  // dark brown
    case MismatchClass::Traversal:
      return {0, 0, 255};  // pure blue
    case MismatchClass::Other:
      return {120, 0, 170};  // purple
    default:
      return {0, 0, 0};
  }
}

namespace {
constexpr glm::u8vec3 kAgreeSwatch{80, 80, 80};  // a grey of the dimmed backdrop
}

Image8 mismatch_overlay(const MismatchReport& report, const FrameBuffer& a) {
  // The legend: a swatch and a title per class ("float vertex transform 123456"), grey for the agreeing pixels,
  // then the shadow sides and the verdicts, as wide as its widest line at the frame's text scale.
  const int scale = std::max(1, a.height / 300), line = 14 * scale, x0 = a.width + 8 * scale;
  std::vector<std::pair<glm::u8vec3, std::string>> swatches = {{kAgreeSwatch, "agree (left image, dimmed)"}};
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c)
    swatches.push_back({mismatch_color(MismatchClass(c)),
                        std::string(mismatch_title(MismatchClass(c))) + " " + std::to_string(report.count[c])});
  // Against the exact shadow rays, the side that got each shadow pixel wrong.
  std::vector<std::string> notes = {"shadow wrong: left " + std::to_string(report.shadow_wrong_left) + ", right " +
                                    std::to_string(report.shadow_wrong_right)};
  // The referee's verdicts on the pixels where the two sides show different primitives or shadows.
  std::string verdicts = "referee:";
  for (size_t v = 1; v < size_t(Verdict::Count); ++v)
    verdicts += std::string(" ") + kVerdictNames[v] + " " + std::to_string(report.verdicts[v]);
  notes.push_back(verdicts);
  int legend_w = text_width("mismatch classes", scale) + 16 * scale;
  for (const auto& [colour, label] : swatches)
    legend_w = std::max(legend_w, 14 * scale + text_width(label, scale) + 16 * scale);
  for (const std::string& n : notes) legend_w = std::max(legend_w, text_width(n, scale) + 16 * scale);
  const int legend_h = 6 * scale + int(1 + swatches.size() + notes.size()) * line + 12 * scale;
  Image8 img(a.width + legend_w, std::max(a.height, legend_h), glm::u8vec3(32));
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      size_t i = a.index(x, y);
      MismatchClass c = report.pixel[i];
      if (c != MismatchClass::None) {
        img.set(x, y, mismatch_color(c));
      } else {
        // Agreeing pixels: the left image's luminance, dimmed, so the classes stand out.
        glm::vec3 col = a.color[i];
        uint8_t g = uint8_t(srgb_encode(0.2126f * col.r + 0.7152f * col.g + 0.0722f * col.b) / 3 + 20);
        img.set(x, y, {g, g, g});
      }
    }
  }
  draw_text(img, x0, 6 * scale, "mismatch classes", {255, 255, 255}, scale);
  int y = 6 * scale + line + 4 * scale;
  for (const auto& [colour, label] : swatches) {
    img.fill_rect(x0, y, 10 * scale, 10 * scale, colour);
    draw_text(img, x0 + 14 * scale, y + scale, label, {230, 230, 230}, scale);
    y += line;
  }
  y += 4 * scale;
  for (const std::string& n : notes) {
    draw_text(img, x0, y, n, {230, 230, 230}, scale);
    y += line;
  }
  return img;
}

}  // namespace rastray
