#include "viewer/referee_view.h"

#include <algorithm>

#include "common/image/srgb.h"
#include "compare/mismatch_words.h"

namespace rastray::viewer {

Image8 referee_image(const MismatchReport* report, const FrameBuffer& left) {
  Image8 img(left.width, left.height);
  const bool judged = report && report->pixel.size() == left.color.size();
  for (int y = 0; y < left.height; ++y)
    for (int x = 0; x < left.width; ++x) {
      size_t i = left.index(x, y);
      MismatchClass c = judged ? report->pixel[i] : MismatchClass::None;
      if (c != MismatchClass::None) {
        img.set(x, y, mismatch_color(c));
        continue;
      }
      // As compare's mismatch_overlay: the luminance (Rec. 709 weights) in sRGB, a third of it, over 20.
      glm::vec3 col = left.color[i];
      uint8_t g = uint8_t(srgb_encode(0.2126f * col.r + 0.7152f * col.g + 0.0722f * col.b) / 3 + 20);
      img.set(x, y, {g, g, g});
    }
  return img;
}

std::string verdict_words(Verdict v, const std::string& left, const std::string& right) {
  const bool same = left == right;
  switch (v) {
    case Verdict::LeftRight:
      return (same ? "left" : left) + " correct";
    case Verdict::RightRight:
      return (same ? "right" : right) + " correct";
    case Verdict::BothWrong:
      return "both wrong";
    case Verdict::Tie:
      return "exact tie";
    default:
      return "no verdict (the same primitive)";
  }
}

std::string class_words(MismatchClass c) { return mismatch_title(c); }

}  // namespace rastray::viewer
