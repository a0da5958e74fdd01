// The categorical overlay of the mismatch classes (mismatch.h): a colour per class, a legend, the verdicts.
#include <algorithm>
#include <string>

#include "common/image/font.h"
#include "common/image/srgb.h"
#include "compare/mismatch.h"

namespace rastray {

glm::u8vec3 mismatch_color(MismatchClass c) {
  switch (c) {
    case MismatchClass::FillRuleEdge:
      return {255, 220, 0};
    case MismatchClass::DepthTie:
      return {0, 200, 255};
    case MismatchClass::EdgeRounding:
      return {255, 150, 150};
    case MismatchClass::DepthRounding:
      return {150, 120, 255};
    case MismatchClass::DepthQuantization:
      return {60, 90, 255};
    case MismatchClass::FloatTransform:
      return {120, 160, 200};
    case MismatchClass::Clipping:
      return {255, 120, 0};
    case MismatchClass::ShadowAcne:
      return {0, 230, 90};
    case MismatchClass::LightLeak:
      return {255, 255, 255};
    case MismatchClass::ShadowEdge:
      return {170, 255, 0};
    case MismatchClass::Tessellation:
      return {255, 0, 220};
    case MismatchClass::Other:
      return {255, 40, 40};
    default:
      return {0, 0, 0};
  }
}

Image8 mismatch_overlay(const MismatchReport& report, const FrameBuffer& a) {
  // The legend is as wide as its widest label ("depth_quantization 123456" at the frame's text scale).
  const int scale = std::max(1, a.height / 300), line = 14 * scale, x0 = a.width + 8 * scale;
  std::vector<std::string> labels(static_cast<size_t>(MismatchClass::Count));
  int legend_w = text_width("mismatch classes", scale) + 16 * scale;
  for (size_t c = 1; c < labels.size(); ++c) {
    labels[c] = std::string(kMismatchNames[c]) + " " + std::to_string(report.count[c]);
    legend_w = std::max(legend_w, 14 * scale + text_width(labels[c], scale) + 16 * scale);
  }
  // Against the exact shadow rays, the side that got each shadow pixel wrong.
  const std::string wrong = "shadow wrong: left " + std::to_string(report.shadow_wrong_left) + ", right " +
                            std::to_string(report.shadow_wrong_right);
  legend_w = std::max(legend_w, text_width(wrong, scale) + 16 * scale);
  // The referee's verdicts on the pixels where the two sides show different primitives or shadows.
  std::string verdicts = "referee:";
  for (size_t v = 1; v < size_t(Verdict::Count); ++v)
    verdicts += std::string(" ") + kVerdictNames[v] + " " + std::to_string(report.verdicts[v]);
  legend_w = std::max(legend_w, text_width(verdicts, scale) + 16 * scale);
  Image8 img(a.width + legend_w, std::max(a.height, 200), glm::u8vec3(32));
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
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) {
    int y = 6 * scale + int(c) * line + 4 * scale;
    img.fill_rect(x0, y, 10 * scale, 10 * scale, mismatch_color(MismatchClass(c)));
    draw_text(img, x0 + 14 * scale, y + scale, labels[c], {230, 230, 230}, scale);
  }
  draw_text(img, x0, 6 * scale + int(MismatchClass::Count) * line + 8 * scale, wrong, {230, 230, 230}, scale);
  draw_text(img, x0, 6 * scale + (int(MismatchClass::Count) + 1) * line + 8 * scale, verdicts, {230, 230, 230}, scale);
  return img;
}

}  // namespace rastray
