// The classic mistakes a student's loop makes, each as rastray re-renders it with one of its own variants
// (docs/grading.md, "The hypotheses"). A hypothesis explains a wrong pixel only where its rendering
// reproduces what the student wrote there; a pixel no hypothesis reproduces stays unexplained.
//
// A variant's frame differs from the truth for two reasons: the variant, and whatever its renderer does
// differently anyway (the fast rasterizer's shadow maps, say). So a variant is compared with the same renderer
// at its default options, and only the pixels where the two differ take the variant's answer; everywhere else
// the hypothesis is the truth. What a hypothesis claims is then the variant's own effect, nothing more.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "cli/grade/rendition.h"
#include "cli/grade/truth.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::cli::grade {

// Which of the student's loops a mistake can come from.
enum class LoopKind { Any, Raster, Raytrace };

struct Hypothesis {
  std::string_view key;  // grade.json and the cause map's legend: "no_top_left"
  std::string_view title;  // a student reads it: "no top-left rule"
  std::string_view why;  // one or two sentences: what the loop did and what the convention says
  std::string_view variant;  // what rastray re-renders: "raster --no-top-left"
  LoopKind loop = LoopKind::Any;
};

// The list, in the order ties between equal counts are broken.
const std::vector<Hypothesis>& hypotheses();
const Hypothesis* hypothesis_named(std::string_view key);

// A hypothesis's renderings: a pixel is reproduced when any one of them reproduces it (shadow acne has one
// per set of lights that can shadow themselves).
struct HypothesisFrames {
  const Hypothesis* hypothesis = nullptr;
  std::vector<Rendition> frames;
};

// Renders every hypothesis that fits `loop` for `scene` (options: the truth's, e.g. nearest texels).
std::vector<HypothesisFrames> render_hypotheses(const Scene& scene, const RenderOptions& options, const Truth& truth,
                                                LoopKind loop);

}  // namespace rastray::cli::grade
