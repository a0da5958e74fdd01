#include "viewer/shadow_view.h"

namespace rastray::viewer {

Image8 shadow_diff_image(const FrameBuffer& a, const FrameBuffer& b, ShadowCounts& counts) {
  counts = {};
  counts.known = a.shadows_recorded && b.shadows_recorded;
  Image8 image(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = a.index(x, y);
      glm::u8vec3 c = kShadowNothing;
      if (counts.known && a.covered(i) && a.prim[i] == b.prim[i]) {
        const uint8_t sa = a.shadowed[i], sb = b.shadowed[i];
        if (sa == sb) {
          c = sa ? kShadowBoth : kShadowLitBoth;
          ++(sa ? counts.shadow_both : counts.lit_both);
        } else if (sa && sb) {
          c = kShadowOtherLights;
          ++counts.other_lights;
        } else {
          c = sa ? kShadowLeftOnly : kShadowRightOnly;
          ++(sa ? counts.left_only : counts.right_only);
        }
      }
      image.set(x, y, c);
    }
  return image;
}

}  // namespace rastray::viewer
