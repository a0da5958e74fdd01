// What the "who is right" diff mode shows: each disagreeing pixel in its mismatch class's colour
// (mismatch_color, as compare's mismatch_classes.png), the agreeing pixels as the left image's luminance
// dimmed, and the referee's verdicts in plain words with the renderers' names.
#pragma once
#include <string>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"
#include "compare/mismatch.h"

namespace rastray::viewer {

// The panel's picture; without a report (the frames not yet judged) only the dimmed left image.
Image8 referee_image(const MismatchReport* report, const FrameBuffer& left);

// "raytrace correct", "both wrong", "exact tie" (for Verdict::None: both show the same primitive, at another
// depth or shade, so there is nothing to judge). When both sides are the same renderer, "left correct" and
// "right correct".
std::string verdict_words(Verdict v, const std::string& left, const std::string& right);
// "shadow edge" for MismatchClass::ShadowEdge: the class's name with spaces.
std::string class_words(MismatchClass c);

}  // namespace rastray::viewer
