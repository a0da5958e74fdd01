// One pixel's visibility judged (mismatch.h's classes but the shadow ones): where the two sides show
// different primitives, the referee's exact first hit and why the wrong side missed it; where they show the
// same primitive at depths further apart than both rounding bounds, the exact depth and which side is off.
// The cause is named by what the wrong side is (side.h), never by its renderer's name.
#pragma once
#include <glm/glm.hpp>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "compare/mismatch.h"

namespace rastray {

inline constexpr int kColorSteps = 2;  // "the same colour": within two 8-bit steps
// The largest channel difference of two linear colours, in 8-bit sRGB steps.
int color_difference(const glm::vec3& a, const glm::vec3& b);

struct PixelContext {
  const Scene& scene;
  const CameraFrame& cam;
  const FrameBuffer &a, &b;
  const SideFacts& sides;
  const VisibilityReferee* referee;  // built when the frames differ in a primitive or a depth
};

struct Judged {
  MismatchClass c = MismatchClass::None;
  Verdict verdict = Verdict::None;
  Disagreement kind = Disagreement::None;
};

// Coverage, primitive and same-primitive depth disagreements at (x, y). For the same primitive at depths
// within both bounds in other colours, `shadow` is set: the shadow classes decide that pixel.
Judged judge_visibility(const PixelContext& k, int x, int y, bool& shadow);

}  // namespace rastray
