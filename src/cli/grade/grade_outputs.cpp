#include "cli/grade/grade_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/image/font.h"

namespace rastray::cli::grade {

namespace {

// One colour per hypothesis, by its place in the list (hypotheses.cpp); unexplained pixels are white.
constexpr glm::u8vec3 kPalette[] = {{230, 60, 60},  {60, 160, 230}, {250, 200, 40},  {160, 90, 220},
                                    {60, 200, 120}, {240, 130, 40}, {200, 120, 160}, {120, 220, 230},
                                    {170, 200, 60}, {230, 90, 190}, {100, 120, 240}, {200, 170, 120}};
constexpr glm::u8vec3 kUnexplainedColour{255, 255, 255};

glm::u8vec3 colour_of(const Hypothesis* h) {
  const auto& list = hypotheses();
  const size_t k = size_t(h - list.data());
  return kPalette[k % std::size(kPalette)];
}

std::string rgb_words(glm::u8vec3 c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}
std::string prim_words(uint32_t p) { return p == kNoPrim ? "nothing" : "primitive " + std::to_string(p); }
std::string percent(uint64_t part, uint64_t whole) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", whole ? 100.0 * double(part) / double(whole) : 0.0);
  return b;
}
glm::u8vec3 student_colour(const StudentOutputs& s, size_t i) {
  return {s.image.rgb[3 * i], s.image.rgb[3 * i + 1], s.image.rgb[3 * i + 2]};
}

// "(x, y): you wrote ...; the exact answer is ... [on an exact tie of ...]."
std::string example_words(const GradeContext& g, size_t i) {
  const Rendition& t = g.truth.answer;
  const int x = int(i % size_t(t.width)), y = int(i / size_t(t.width));
  std::string w = "(" + std::to_string(x) + ", " + std::to_string(y) + "): you wrote colour " +
                  rgb_words(student_colour(g.student, i));
  if (g.student.prim) w += " and " + prim_words((*g.student.prim)[i]);
  w += "; the exact answer is " + prim_words(t.prim[i]) + ", colour " + rgb_words(t.colour(i));
  const ExactHit& e = g.truth.exact[i];
  if (e.edge_tie && e.candidates.size() > 1) {
    w += " (the centre is exactly on an edge of";
    for (uint32_t c : e.candidates) w += " " + (c == kNoPrim ? std::string("the background") : std::to_string(c));
    w += ")";
  }
  return w + ".";
}

nlohmann::json pixel_json(const GradeContext& g, size_t i) {
  const Rendition& t = g.truth.answer;
  nlohmann::json s = {
      {"colour", {student_colour(g.student, i).r, student_colour(g.student, i).g, student_colour(g.student, i).b}}};
  if (g.student.prim) s["prim"] = (*g.student.prim)[i] == kNoPrim ? -1 : int64_t((*g.student.prim)[i]);
  nlohmann::json exact = {{"prim", t.prim[i] == kNoPrim ? -1 : int64_t(t.prim[i])},
                          {"colour", {t.colour(i).r, t.colour(i).g, t.colour(i).b}},
                          {"edge_tie", g.truth.exact[i].edge_tie},
                          {"depth_tie", g.truth.exact[i].depth_tie}};
  if (!std::isinf(t.depth[i])) exact["depth"] = t.depth[i];
  return {{"x", i % size_t(t.width)}, {"y", i / size_t(t.width)}, {"student", s}, {"exact", exact}};
}

}  // namespace

Score score_of(const GradeContext& g) {
  const Attribution& a = g.attribution;
  const double n = double(std::max<uint64_t>(a.pixels, 1));
  Score s;
  s.image = 70.0 * (1.0 - double(a.colour_wrong) / n);
  if (g.student.prim) s.prim = 20.0 * (1.0 - double(a.prim_wrong) / n);
  if (a.depth_wrong) s.depth = 10.0 * (1.0 - double(*a.depth_wrong) / n);
  s.passed = a.wrong == 0 && a.depth_wrong.value_or(0) == 0;
  return s;
}

Image8 cause_map(const GradeContext& g) {
  const Rendition& t = g.truth.answer;
  const Attribution& a = g.attribution;
  const int k = std::max(1, 512 / std::max(t.width, t.height));  // small frames drawn k x k per pixel
  const int scale = 1, line = 14, w = t.width * k, h = t.height * k, x0 = w + 8;
  std::vector<std::pair<glm::u8vec3, std::string>> rows = {{{80, 80, 80}, "right (exact image, dimmed)"}};
  for (const CauseCount& c : a.causes)
    if (c.assigned)
      rows.push_back({colour_of(c.hypothesis), std::string(c.hypothesis->title) + ": " + std::to_string(c.assigned)});
  if (a.unexplained) rows.push_back({kUnexplainedColour, "unexplained: " + std::to_string(a.unexplained)});
  int legend_w = 0;
  for (const auto& r : rows) legend_w = std::max(legend_w, 14 + text_width(r.second, scale) + 16);
  Image8 img(w + 8 + legend_w, std::max(h, 20 + int(rows.size() + 1) * line), glm::u8vec3(32));
  for (size_t i = 0; i < t.pixels(); ++i) {
    const int x = int(i % size_t(t.width)), y = int(i / size_t(t.width));
    glm::u8vec3 c;
    if (a.cause[i] == kRight) {
      const glm::u8vec3 e = t.colour(i);
      const uint8_t grey = uint8_t((int(e.r) * 54 + int(e.g) * 183 + int(e.b) * 19) / 256 / 3 + 20);
      c = {grey, grey, grey};
    } else {
      c = a.cause[i] == kUnexplained ? kUnexplainedColour : colour_of(a.causes[a.cause[i]].hypothesis);
    }
    img.fill_rect(x * k, y * k, k, k, c);
  }
  draw_text(img, x0, 6, "causes of the wrong pixels", {255, 255, 255}, scale);
  int y = 6 + line + 4;
  for (const auto& [colour, label] : rows) {
    img.fill_rect(x0, y, 10, 10, colour);
    draw_text(img, x0 + 14, y + 1, label, {230, 230, 230}, scale);
    y += line;
  }
  return img;
}

std::string report_text(const GradeContext& g) {
  const Attribution& a = g.attribution;
  const Score s = score_of(g);
  std::string r = "rastray grade: " + g.dir + " against the exact answer for " + g.scene + "\n\n";
  r += std::to_string(a.pixels) + " pixels: " + std::to_string(a.pixels - a.wrong) + " right, " +
       std::to_string(a.wrong) + " wrong (" + percent(a.wrong, a.pixels) + "). A pixel is right when its colour is " +
       "within " + std::to_string(g.tolerances.colour) + " levels of 255 per channel" +
       (g.student.prim ? " and its primitive id is the exact one" : "") + ".\n";
  if (a.depth_wrong) r += "Depth: " + std::to_string(*a.depth_wrong) + " pixels off by more than 0.1 %.\n";
  if (a.shadow_wrong) r += "Shadow mask: " + std::to_string(*a.shadow_wrong) + " covered pixels differ.\n";
  char score[64];
  std::snprintf(score, sizeof score, "Score: %.2f of 100 (%s).\n", s.total(), s.passed ? "pass" : "not yet");
  r += score;
  if (g.lockstep) r += "\n" + g.lockstep->words();
  if (a.wrong == 0) return r + "\nEvery pixel is right. Nothing to explain.\n";
  r += "\nWhat went wrong, most pixels first:\n";
  int n = 0;
  for (const CauseCount& c : a.causes) {
    if (!c.assigned) continue;
    r += "\n" + std::to_string(++n) + ". " + std::string(c.hypothesis->title) + ": " + std::to_string(c.assigned) +
         " pixels (" + percent(c.assigned, a.wrong) + " of the wrong ones).\n   " + std::string(c.hypothesis->why) +
         "\n   rastray reproduces these pixels with: " + std::string(c.hypothesis->variant) + ".\n";
    for (size_t i : c.examples) r += "   - " + example_words(g, i) + "\n";
  }
  if (a.unexplained) {
    r += "\nUnexplained: " + std::to_string(a.unexplained) + " pixels (" + percent(a.unexplained, a.wrong) +
         "). No mistake rastray knows reproduces them; look at these yourself.\n";
    for (size_t i : a.unexplained_examples) r += "   - " + example_words(g, i) + "\n";
  }
  return r;
}

nlohmann::json grade_json(const GradeContext& g) {
  const Attribution& a = g.attribution;
  const Score s = score_of(g);
  nlohmann::json j = {
      {"scene", g.scene},
      {"dir", g.dir},
      {"width", g.truth.answer.width},
      {"height", g.truth.answer.height},
      {"files", g.student.files},
      {"tolerance", {{"colour_levels", g.tolerances.colour}, {"depth_relative", g.tolerances.depth_relative}}},
      {"pixels", a.pixels},
      {"wrong", a.wrong},
      {"colour_wrong", a.colour_wrong},
      {"prim_wrong", a.prim_wrong},
      {"unexplained", a.unexplained},
      {"score", s.total()},
      {"passed", s.passed}};
  j["depth_wrong"] = a.depth_wrong ? nlohmann::json(*a.depth_wrong) : nlohmann::json(nullptr);
  j["shadow_wrong"] = a.shadow_wrong ? nlohmann::json(*a.shadow_wrong) : nlohmann::json(nullptr);
  j["main_cause"] = a.main_cause() ? nlohmann::json(a.main_cause()->key) : nlohmann::json(nullptr);
  j["causes"] = nlohmann::json::array();
  for (const CauseCount& c : a.causes) {
    nlohmann::json e = {{"key", c.hypothesis->key},         {"title", c.hypothesis->title},
                        {"variant", c.hypothesis->variant}, {"pixels", c.assigned},
                        {"explains", c.explains},           {"examples", nlohmann::json::array()}};
    for (size_t i : c.examples) e["examples"].push_back(pixel_json(g, i));
    j["causes"].push_back(e);
  }
  j["unexplained_examples"] = nlohmann::json::array();
  for (size_t i : a.unexplained_examples) j["unexplained_examples"].push_back(pixel_json(g, i));
  if (g.student.has_trace) j["trace_events"] = g.student.trace.size();
  if (const Lockstep* l = g.lockstep) {
    auto test = [](const std::optional<TraceTest>& t) {
      return t ? nlohmann::json{{"prim", t->prim}, {"x", t->x}, {"y", t->y}, {"accepted", t->accepted}}
               : nlohmann::json(nullptr);
    };
    j["lockstep"] = {{"loop", l->loop},
                     {"theirs", l->theirs},
                     {"ours", l->ours},
                     {"matched", l->matched},
                     {"in_lockstep", l->in_lockstep()},
                     {"their_test", test(l->their_test)},
                     {"our_test", test(l->our_test)}};
  }
  return j;
}

nlohmann::json gradescope_json(const GradeContext& g) {
  const Attribution& a = g.attribution;
  const Score s = score_of(g);
  auto round2 = [](double v) { return std::round(v * 100.0) / 100.0; };
  nlohmann::json tests = nlohmann::json::array();
  tests.push_back(
      {{"name", "image"},
       {"score", round2(s.image)},
       {"max_score", 70},
       {"output", std::to_string(a.pixels - a.colour_wrong) + " of " + std::to_string(a.pixels) + " pixels within " +
                      std::to_string(g.tolerances.colour) + " levels of the exact colour"}});
  tests.push_back({{"name", "primitive ids"},
                   {"score", round2(s.prim)},
                   {"max_score", 20},
                   {"output", g.student.prim ? std::to_string(a.pixels - a.prim_wrong) + " of " +
                                                   std::to_string(a.pixels) + " pixels show the exact primitive"
                                             : std::string("no prim.png or prim.pfm written")}});
  tests.push_back({{"name", "depth"},
                   {"score", round2(s.depth)},
                   {"max_score", 10},
                   {"output", a.depth_wrong ? std::to_string(a.pixels - *a.depth_wrong) + " of " +
                                                  std::to_string(a.pixels) + " depths within 0.1 %"
                                            : std::string("no depth.pfm written")}});
  for (const CauseCount& c : a.causes)
    if (c.assigned)
      tests.push_back({{"name", "cause: " + std::string(c.hypothesis->title)},
                       {"score", 0},
                       {"max_score", 0},
                       {"output", std::to_string(c.assigned) + " wrong pixels. " + std::string(c.hypothesis->why)}});
  if (a.unexplained)
    tests.push_back({{"name", "unexplained pixels"},
                     {"score", 0},
                     {"max_score", 0},
                     {"output", std::to_string(a.unexplained) + " wrong pixels no known mistake reproduces"}});
  return {{"score", round2(s.total())}, {"output", report_text(g)}, {"visibility", "visible"}, {"tests", tests}};
}

}  // namespace rastray::cli::grade
