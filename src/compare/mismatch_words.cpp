#include "compare/mismatch_words.h"

#include <array>

namespace rastray {

namespace {
struct Words {
  const char* title;
  const char* explanation;
};

// In the order of MismatchClass.
constexpr std::array<Words, size_t(MismatchClass::Count)> kWords = {{
    {"agree", "both sides show the same surface, depth and colour"},
    {"exact edge tie", "the ray passes exactly through an edge; the tie rules chose other tied triangles"},
    {"depth tie", "two surfaces at exactly the same depth; the sides chose other tied surfaces"},
    {"edge rounding", "a pixel centre within 1/16 px of an edge: a side's edge arithmetic rounded wrong"},
    {"depth rounding", "two surfaces within 1e-6 in depth: a side's depth arithmetic ordered them wrong"},
    {"depth buffer format", "a side's depth buffer format (float, reversed, 24-bit z) put the wrong surface in front"},
    {"float vertex transform", "the same surface moved by a side's vertices transformed in float (gl)"},
    {"near/far clipping", "a surface at the near or far plane: one side clipped it"},
    {"shadow acne", "one side dark where the point is lit: the surface shadowed itself"},
    {"light leak", "one side lit where something blocks the light"},
    {"shadow edge", "an exact shadow outline within 3 px: the two draw the outline elsewhere"},
    {"tessellation", "a curved surface: the wrong side's triangles against the exact shape"},
    {"root finding", "a curved surface: the wrong side's root finder found another root, or none"},
    {"float arithmetic", "away from any edge: the wrong side's float ray test or edge functions rounded"},
    {"traversal", "an exact raycaster lost or gained a surface far from any edge: its traversal"},
    {"other", "none of the causes above"},
}};
}  // namespace

const char* mismatch_title(MismatchClass c) { return c < MismatchClass::Count ? kWords[size_t(c)].title : "?"; }

const char* mismatch_explanation(MismatchClass c) {
  return c < MismatchClass::Count ? kWords[size_t(c)].explanation : "?";
}

std::string mismatch_title_and_name(MismatchClass c) {
  return std::string(mismatch_title(c)) + " (" + kMismatchNames[size_t(c)] + ")";
}

}  // namespace rastray
