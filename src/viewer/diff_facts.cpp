// The diff panel's facts: its colour key (swatches and bars), the mismatch counts of compare/diff.h, the
// exact referee's classes and verdicts (all of them, and by kind of disagreement: compare's referee_by_kind
// and depth_mismatch), and the shadow mode's counts.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/image/heatmap.h"
#include "compare/mismatch_words.h"
#include "viewer/drawn_pixels.h"
#include "viewer/panel_facts.h"
#include "viewer/referee_view.h"
#include "viewer/shadow_view.h"

namespace rastray::viewer {

namespace {
ImU32 to_imgui(glm::u8vec3 c) { return IM_COL32(c.r, c.g, c.b, 255); }

Fact swatch(glm::u8vec3 colour, const std::string& text, const std::string& tooltip = "") {
  Fact f{"", text, "", tooltip};
  f.swatch = to_imgui(colour);
  return f;
}

Fact pixels(const std::string& key, const std::string& words, uint64_t n, const std::string& tooltip) {
  return {key, words + " " + thousands(n) + " px", "px", tooltip, n};
}

FactLine bar_line(std::function<void(float)> draw, int priority) {
  FactLine l;
  l.priority = priority;
  l.custom_height = colour_bar_height();
  l.custom = std::move(draw);
  return l;
}

FactLine words(const std::string& text, int priority, bool dim = false) {
  Fact f{"", text};
  f.dim = dim;
  return fact_line(f, priority);
}

// The kinds of disagreement the referee judged, in the lecture's words (compare/mismatch.h's Disagreement).
const char* kind_words(size_t kind) {
  switch (Disagreement(kind)) {
    case Disagreement::Coverage:
      return "one side shows nothing";
    case Disagreement::Primitive:
      return "another primitive";
    case Disagreement::Depth:
      return "same primitive, another depth";
    case Disagreement::Shadow:
      return "same surface, another shadow";
    default:
      return "?";
  }
}

// The key of the signed depth, colour and mismatch modes.
void add_key(const DiffFactsInput& in, FactList& out) {
  const ColourBarLabels& n = in.names;
  const DiffPanel& d = *in.diff;
  FactLine sw;
  sw.priority = 2;
  switch (in.settings.mode) {
    case DiffMode::SignedDepth: {
      out.push_back(words("eye depth " + n.left + " − " + n.right + " (scene units, symlog)", 3));
      const double scale = d.scale();
      out.push_back(bar_line([scale](float w) { draw_depth_bar(scale, w); }, 3));
      sw.items = {swatch(kHeatPositiveEnd, n.left + " farther"),
                  swatch(kHeatNegativeEnd, n.left + " nearer"),
                  swatch(kHeatEqual, "equal depth"),
                  swatch(kHeatPrimMismatch, "other primitive"),
                  swatch(kHeatOnlyA, n.left + " only"),
                  swatch(kHeatOnlyB, n.right + " only"),
                  swatch(kHeatMissBoth, "both miss")};
      break;
    }
    case DiffMode::Color: {
      out.push_back(words("largest channel difference, 8-bit sRGB levels", 3));
      const float gain = in.settings.color_gain;
      out.push_back(bar_line([gain](float w) { draw_grey_bar(gain, w); }, 3));
      break;
    }
    case DiffMode::Mismatches:
      out.push_back(words("pixels the two loops classify differently", 3));
      sw.items = {swatch(kHeatOnlyA, n.left + " only"), swatch(kHeatOnlyB, n.right + " only"),
                  swatch(kHeatPrimMismatch, "other primitive")};
      break;
    default:
      break;
  }
  if (!sw.items.empty()) out.push_back(sw);
}

void add_referee(const DiffFactsInput& in, FactList& out) {
  const RefereeResult* judged = in.diff->referee();
  if (!judged) {
    out.push_back(words("the exact referee, once both frames are final: " + in.diff->referee_status(), 1));
    return;
  }
  const MismatchReport& r = judged->report;
  // The colour key, a line per class, the largest first: where room is short (the projector's column) the
  // key to the picture's main colour is kept with the verdicts, the smaller classes after them.
  std::vector<size_t> present;
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c)
    if (r.count[c]) present.push_back(c);
  std::stable_sort(present.begin(), present.end(), [&](size_t a, size_t b) { return r.count[a] > r.count[b]; });
  for (size_t c : present) {
    Fact f = pixels(std::string("diff.referee.class.") + kMismatchNames[c], class_words(MismatchClass(c)), r.count[c],
                    mismatch_explanation(MismatchClass(c)));
    f.swatch = to_imgui(mismatch_color(MismatchClass(c)));
    out.push_back(fact_line(f, c == present.front() ? 1 : 2));
  }
  if (present.empty())
    out.push_back(words("the two frames agree on every pixel: the same primitive, depth and shadow", 1));
  // The verdicts in words: which side the exact first hit (or the exact shadow rays) agrees with.
  FactLine verdicts;
  verdicts.priority = 1;
  for (Verdict v : {Verdict::LeftRight, Verdict::RightRight, Verdict::BothWrong, Verdict::Tie})
    verdicts.items.push_back(pixels(std::string("diff.referee.") + kVerdictNames[size_t(v)],
                                    verdict_words(v, in.names.left, in.names.right), r.verdicts[size_t(v)],
                                    "pixels where the exact referee agrees with this answer"));
  out.push_back(verdicts);
  // By kind of disagreement (compare's referee_by_kind), the kinds that occur.
  for (size_t k = 1; k < size_t(Disagreement::Count); ++k) {
    uint64_t total = 0;
    for (size_t v = 1; v < size_t(Verdict::Count); ++v) total += r.by_kind[k][v];
    if (total == 0) continue;
    FactLine line;
    line.priority = 3;
    line.items.push_back({"", std::string(kind_words(k)) + ":"});
    for (Verdict v : {Verdict::LeftRight, Verdict::RightRight, Verdict::BothWrong, Verdict::Tie})
      line.items.push_back(
          pixels(std::string("diff.referee_by_kind.") + kDisagreementNames[k] + "." + kVerdictNames[size_t(v)],
                 verdict_words(v, in.names.left, in.names.right), r.by_kind[k][size_t(v)],
                 std::string("of the pixels where ") + kind_words(k) + ", those the referee gives this answer"));
    out.push_back(line);
  }
  out.push_back(
      fact_line(pixels("diff.depth_mismatch", "same primitive, depths apart beyond rounding:", r.depth_mismatch,
                       "both show the same primitive, at depths further apart than both sides' rounding bounds"),
                4));
  uint64_t classed = 0, with_verdict = 0;
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) classed += r.count[c];
  for (size_t v = 1; v < size_t(Verdict::Count); ++v) with_verdict += r.verdicts[v];
  if (classed > with_verdict) {
    Fact f = pixels("diff.referee.no_verdict", "no verdict (same primitive, another shade):", classed - with_verdict,
                    "pixels with a class but no verdict: both show the same primitive, at another depth or shade");
    f.dim = true;
    out.push_back(fact_line(f, 5));
  }
}

void add_shadows(const DiffFactsInput& in, FactList& out) {
  const ShadowCounts& k = in.diff->shadow_counts();
  if (!k.known) {
    out.push_back(words("a side records no shadows (gl's are inside its shader)", 1));
    return;
  }
  const std::string& l = in.names.left;
  const std::string& r = in.names.right;
  FactLine counts;
  counts.priority = 1;
  auto add = [&](glm::u8vec3 c, const char* key, const std::string& words, uint64_t n, const std::string& tip) {
    Fact f = pixels(std::string("diff.shadows.") + key, words, n, tip);
    f.swatch = to_imgui(c);
    counts.items.push_back(f);
  };
  add(kShadowLeftOnly, "left_only", "shadow on " + l + " only", k.left_only, "in shadow on the left, lit on the right");
  add(kShadowRightOnly, "right_only", "on " + r + " only", k.right_only, "in shadow on the right, lit on the left");
  add(kShadowBoth, "both", "on both", k.shadow_both, "in shadow on both sides");
  add(kShadowLitBoth, "lit_both", "lit on both", k.lit_both, "lit on both sides");
  out.push_back(counts);
  FactLine rest;
  rest.priority = 4;
  rest.items = {swatch(kShadowOtherLights, "other lights"), swatch(kShadowNothing, "no common surface")};
  out.push_back(rest);
}

void add_figures(const DiffFactsInput& in, FactList& out) {
  const auto& report = in.diff->report();
  if (!report) return;
  FactLine counts;
  counts.priority = in.settings.mode == DiffMode::Referee ? 4 : 2;  // the referee's classes say more
  counts.items.push_back(pixels("diff.coverage_mismatch", "one side only", report->coverage_mismatch,
                                "pixels where one loop found a surface and the other none"));
  counts.items.push_back(pixels("diff.prim_mismatch", "other primitive", report->prim_mismatch,
                                "pixels where both found a surface, not the same one"));
  out.push_back(counts);
  char text[96];
  FactLine depth;
  depth.priority = 4;
  std::snprintf(text, sizeof text, "depth |Δ| mean %.2g", report->depth_abs.mean);
  depth.items.push_back({"diff.depth_abs.mean", text, "scene units",
                         "the eye-depth difference, averaged over the pixels both cover", report->depth_abs.mean});
  std::snprintf(text, sizeof text, "max %.2g", report->depth_abs.max);
  depth.items.push_back(
      {"diff.depth_abs.max", text, "scene units", "the largest eye-depth difference", report->depth_abs.max});
  out.push_back(depth);
  FactLine colour;
  colour.priority = 4;
  if (std::isinf(report->color.psnr)) {
    colour.items.push_back(
        {"diff.color.psnr", "colour identical", "dB", "the two images are the same, level for level", "inf"});
  } else {
    std::snprintf(text, sizeof text, "colour max %.0f levels", report->color.max);
    colour.items.push_back(
        {"diff.color.max", text, "levels", "the largest 8-bit channel difference", report->color.max});
    std::snprintf(text, sizeof text, "PSNR %.1f dB", report->color.psnr);
    colour.items.push_back(
        {"diff.color.psnr", text, "dB", "peak signal-to-noise ratio of the two images", report->color.psnr});
  }
  out.push_back(colour);
  if (!in.diff->report_final()) out.push_back(words("(so far: a frame is still coming)", 5, true));
}
}  // namespace

FactList diff_facts(const DiffFactsInput& in) {
  FactList out;
  if (in.drawn >= 0) {
    // While stepping, first: what is compared, and the key to the checker the loops have not drawn yet.
    FactLine drawn =
        fact_line({"diff.drawn", "counted over the " + thousands(uint64_t(in.drawn)) + " px both loops have drawn",
                   "px", "while stepping, only pixels both loops have reached are compared", in.drawn},
                  1);
    drawn.items.push_back(swatch(kNotDrawnColour, "not yet drawn", "pixels a loop has not reached yet"));
    out.push_back(drawn);
  }
  if (in.settings.mode == DiffMode::Referee) {
    add_referee(in, out);
  } else if (in.settings.mode == DiffMode::Shadows) {
    add_shadows(in, out);
  } else {
    add_key(in, out);
  }
  if (in.settings.mode != DiffMode::Shadows) add_figures(in, out);
  return out;
}

Fact diff_callout(const DiffFactsInput& in) {
  if (in.settings.mode == DiffMode::Shadows) {
    const ShadowCounts& k = in.diff->shadow_counts();
    if (!k.known) return {"", "shadows unknown"};
    return {"diff.callout.shadow_left_only", in.names.left + " only: " + thousands(k.left_only) + " px", "px",
            "pixels in shadow on the left only", k.left_only};
  }
  uint64_t differ = 0;
  if (in.settings.mode == DiffMode::Referee) {
    const RefereeResult* judged = in.diff->referee();
    if (!judged) return {"", "judging…"};
    for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) differ += judged->report.count[c];
  } else {
    const auto& report = in.diff->report();
    if (!report) return {"", "…"};
    differ = report->coverage_mismatch + report->prim_mismatch;
  }
  // While stepping, before the two loops share a drawn pixel there is nothing to compare, not agreement.
  if (in.drawn == 0)
    return {"diff.callout.differ", "no pixel drawn by both yet", "px",
            "while stepping the diff compares only the pixels both loops have drawn: none yet", 0};
  return {"diff.callout.differ", differ == 0 ? "no pixel differs" : thousands(differ) + " px differ", "px",
          in.settings.mode == DiffMode::Referee ? "pixels the exact referee gives a class: the two sides differ there"
                                                : "pixels where the two loops show different primitives (or one none)",
          differ};
}

}  // namespace rastray::viewer
