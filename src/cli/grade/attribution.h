// Which of the student's pixels are wrong, and which hypothesis accounts for each (docs/grading.md, "How a
// pixel is judged"). A pixel is wrong where its colour is further than the tolerance from the exact one, or
// its primitive id (when the student wrote one) is another. A hypothesis explains a wrong pixel when one of
// its frames reproduces the student's pixel: the same id (when written) and a colour within the tolerance.
// The main cause is the hypothesis that explains the most wrong pixels; each wrong pixel goes to the first
// hypothesis, by count, that explains it, and to none when none does.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "cli/grade/hypotheses.h"
#include "cli/grade/student_outputs.h"
#include "cli/grade/truth.h"

namespace rastray::cli::grade {

// The stated tolerances: sRGB levels per channel (a student's double arithmetic against rastray's float shading
// rounds a channel by one level; two leave a margin), and eye depth relative to the exact depth.
struct Tolerances {
  int colour = 2;
  double depth_relative = 1e-3;
};

inline constexpr uint16_t kUnexplained = 0xFFFF;
inline constexpr uint16_t kRight = 0xFFFE;

struct CauseCount {
  const Hypothesis* hypothesis = nullptr;
  uint64_t explains = 0;  // wrong pixels it reproduces, shared or not
  uint64_t assigned = 0;  // wrong pixels given to it
  std::vector<size_t> examples;  // up to three assigned pixels, spread over the image
};

struct Attribution {
  uint64_t pixels = 0, wrong = 0, colour_wrong = 0, prim_wrong = 0;
  std::optional<uint64_t> depth_wrong, shadow_wrong;  // when the student wrote them
  std::vector<uint16_t> cause;  // per pixel: index into `causes`, kRight or kUnexplained
  std::vector<CauseCount> causes;  // the hypotheses tried, most pixels explained first
  uint64_t unexplained = 0;
  std::vector<size_t> unexplained_examples;
  const Hypothesis* main_cause() const;  // null when no hypothesis explains a pixel
};

// Is the student's pixel i wrong against the truth?
bool pixel_wrong(const StudentOutputs& s, const Rendition& truth, size_t i, const Tolerances& tol);

Attribution attribute(const StudentOutputs& s, const Truth& truth, const std::vector<HypothesisFrames>& hyps,
                      const Tolerances& tol);

}  // namespace rastray::cli::grade
