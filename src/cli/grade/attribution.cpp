#include "cli/grade/attribution.h"

#include <algorithm>
#include <cmath>

namespace rastray::cli::grade {

namespace {

glm::u8vec3 student_colour(const StudentOutputs& s, size_t i) {
  return {s.image.rgb[3 * i], s.image.rgb[3 * i + 1], s.image.rgb[3 * i + 2]};
}

bool reproduces(const Rendition& r, const StudentOutputs& s, size_t i, const Tolerances& tol) {
  if (s.prim && (*s.prim)[i] != r.prim[i]) return false;
  return colour_distance(r.colour(i), student_colour(s, i)) <= tol.colour;
}

bool any_reproduces(const HypothesisFrames& h, const StudentOutputs& s, size_t i, const Tolerances& tol) {
  for (const Rendition& r : h.frames)
    if (reproduces(r, s, i, tol)) return true;
  return false;
}

bool depth_wrong(float student, float exact, double relative) {
  if (std::isinf(exact) || std::isinf(student)) return std::isinf(exact) != std::isinf(student);
  return !(std::abs(double(student) - double(exact)) <= relative * std::abs(double(exact)));
}

// Up to three of `pixels` (in scan order): the first, the middle and the last.
std::vector<size_t> spread(const std::vector<size_t>& pixels) {
  if (pixels.size() <= 3) return pixels;
  return {pixels.front(), pixels[pixels.size() / 2], pixels.back()};
}

void count_extras(const StudentOutputs& s, const Truth& truth, const Tolerances& tol, Attribution& a) {
  const Rendition& t = truth.answer;
  if (s.depth) {
    a.depth_wrong = 0;
    for (size_t i = 0; i < t.pixels(); ++i)
      *a.depth_wrong += depth_wrong((*s.depth)[i], t.depth[i], tol.depth_relative);
  }
  if (s.shadow) {
    a.shadow_wrong = 0;
    for (size_t i = 0; i < t.pixels(); ++i) *a.shadow_wrong += t.prim[i] != kNoPrim && (*s.shadow)[i] != t.shadowed[i];
  }
}

}  // namespace

const Hypothesis* Attribution::main_cause() const {
  return !causes.empty() && causes.front().assigned > 0 ? causes.front().hypothesis : nullptr;
}

bool pixel_wrong(const StudentOutputs& s, const Rendition& truth, size_t i, const Tolerances& tol) {
  return !reproduces(truth, s, i, tol);
}

Attribution attribute(const StudentOutputs& s, const Truth& truth, const std::vector<HypothesisFrames>& hyps,
                      const Tolerances& tol) {
  const Rendition& t = truth.answer;
  Attribution a;
  a.pixels = t.pixels();
  a.cause.assign(t.pixels(), kRight);
  // Per wrong pixel, the hypotheses that reproduce it (a bit each).
  std::vector<size_t> wrong;
  std::vector<uint64_t> explained_by;
  for (size_t i = 0; i < t.pixels(); ++i) {
    if (!pixel_wrong(s, t, i, tol)) continue;
    wrong.push_back(i);
    a.colour_wrong += colour_distance(t.colour(i), student_colour(s, i)) > tol.colour;
    a.prim_wrong += s.prim && (*s.prim)[i] != t.prim[i];
    uint64_t bits = 0;
    for (size_t h = 0; h < hyps.size() && h < 64; ++h)
      if (any_reproduces(hyps[h], s, i, tol)) bits |= uint64_t(1) << h;
    explained_by.push_back(bits);
  }
  a.wrong = wrong.size();
  std::vector<size_t> order(hyps.size());
  std::vector<uint64_t> explains(hyps.size(), 0);
  for (size_t h = 0; h < hyps.size(); ++h) {
    order[h] = h;
    for (uint64_t bits : explained_by) explains[h] += bits >> h & 1;
  }
  // Most explained first; equal counts keep the list's order.
  std::stable_sort(order.begin(), order.end(), [&](size_t p, size_t q) { return explains[p] > explains[q]; });
  std::vector<std::vector<size_t>> assigned(hyps.size());
  std::vector<size_t> unexplained;
  for (size_t w = 0; w < wrong.size(); ++w) {
    uint16_t cause = kUnexplained;
    for (size_t rank = 0; rank < order.size(); ++rank)
      if (explained_by[w] >> order[rank] & 1) {
        cause = uint16_t(rank);
        break;
      }
    a.cause[wrong[w]] = cause;
    (cause == kUnexplained ? unexplained : assigned[cause]).push_back(wrong[w]);
  }
  for (size_t rank = 0; rank < order.size(); ++rank)
    a.causes.push_back(
        {hyps[order[rank]].hypothesis, explains[order[rank]], assigned[rank].size(), spread(assigned[rank])});
  a.unexplained = unexplained.size();
  a.unexplained_examples = spread(unexplained);
  count_extras(s, truth, tol, a);
  return a;
}

}  // namespace rastray::cli::grade
