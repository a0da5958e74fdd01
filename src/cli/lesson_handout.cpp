#include "cli/lesson_handout.h"

#include <cstdio>
#include <regex>

#include "cli/input_identity.h"
#include "cli/output_dir.h"
#include "common/image/compose.h"
#include "common/image/png_file.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "viewer/lesson_numbers.h"

namespace rastray::cli {

namespace {
// Light, printable, no external resources: the system's sans-serif, the panels crisp when enlarged.
constexpr const char* kStyle = R"(
body { font-family: sans-serif; color: #1b1b1f; background: #fff; margin: 2em auto; max-width: 1200px; padding: 0 1em; }
h1 { margin-bottom: 0.2em; }
.meta { color: #666; margin-top: 0; }
.step { border-top: 2px solid #ccc; padding-top: 1em; margin-top: 1.5em; break-inside: avoid; page-break-inside: avoid; }
.step h2 { font-size: 1.1em; color: #555; margin: 0 0 0.4em; }
.top { display: flex; gap: 2em; align-items: flex-start; }
.caption { font-size: 1.25em; line-height: 1.45; flex: 1; margin: 0; }
.callout { border: 3px solid #d08a10; border-radius: 8px; padding: 0.4em 0.8em; min-width: 12em; text-align: center; }
.callout .value { font-size: 2.6em; font-weight: bold; color: #a05a00; white-space: nowrap; }
.callout .words { font-size: 1.05em; color: #333; }
.panels { display: flex; flex-wrap: wrap; gap: 0.8em; margin: 1em 0 0.5em; }
figure { margin: 0; flex: 1 1 300px; }
figure img { width: 100%; height: auto; image-rendering: pixelated; border: 1px solid #999; background: #222; }
figcaption { font-size: 0.9em; color: #444; }
.facts { font-size: 0.9em; color: #333; }
code { font-size: 0.85em; background: #f3f3f3; padding: 0.1em 0.3em; word-break: break-all; }
@media print { body { margin: 0; max-width: none; } .step { border-top: 1px solid #999; } }
)";

std::string html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string step_file(size_t step, const std::string& role) {
  char name[64];
  std::snprintf(name, sizeof name, "step-%02zu-%s.png", step + 1, role.c_str());
  return name;
}

// The call-out's text, with the previous step's value when it asks for it.
std::string callout_words(const viewer::Lesson& l, const std::vector<RenderedStep>& steps, size_t i) {
  const viewer::Callout& c = l.steps[i].callout;
  std::optional<double> before = c.before && i > 0 ? steps[i - 1].value : std::nullopt;
  return viewer::callout_text(before, steps[i].value, c.unit, steps[i].yes_no);
}

std::string step_html(const viewer::Lesson& l, const std::vector<RenderedStep>& steps, size_t i) {
  const viewer::LessonStep& s = l.steps[i];
  const RenderedStep& r = steps[i];
  std::string h = "<section class=\"step\" id=\"step-" + std::to_string(i + 1) + "\">\n<h2>Step " +
                  std::to_string(i + 1) + " of " + std::to_string(l.steps.size()) + "</h2>\n<div class=\"top\">\n";
  h += "<p class=\"caption\">" + html(viewer::filled_caption(s.caption, r.numbers)) + "</p>\n";
  if (s.has_callout)
    h += "<div class=\"callout\"><div class=\"value\">" + html(callout_words(l, steps, i)) +
         "</div><div class=\"words\">" + html(s.callout.words) + "</div></div>\n";
  h += "</div>\n<div class=\"panels\">\n";
  for (const StepPanel& p : r.panels)
    h += "<figure><img src=\"" + step_file(i, p.role) + "\" width=\"" + std::to_string(p.image.width) + "\" height=\"" +
         std::to_string(p.image.height) + "\" alt=\"" + html(p.title) + "\"><figcaption>" + html(p.title) +
         "</figcaption></figure>\n";
  h += "</div>\n<ul class=\"facts\">\n";
  for (const std::string& f : r.facts) h += "<li>" + html(f) + "</li>\n";
  for (const std::string& c : r.commands) h += "<li>the same numbers: <code>" + html(c) + "</code></li>\n";
  return h + "</ul>\n</section>\n";
}

std::string index_html(const viewer::Lesson& l, const std::vector<RenderedStep>& steps) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html(l.title) +
                  "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + html(l.title) + "</h1>\n";
  h += "<p class=\"meta\">rastray lesson " + html(l.name) + ", " + std::to_string(l.steps.size()) +
       (l.steps.size() == 1 ? " step" : " steps") + ". In the viewer: <code>rastray view --lesson " + html(l.name) +
       "</code>, the arrow keys walk the steps.</p>\n";
  for (size_t i = 0; i < steps.size(); ++i) h += step_html(l, steps, i);
  return h + "</body>\n</html>\n";
}

nlohmann::json numbers_json(const viewer::Lesson& l, const std::vector<RenderedStep>& steps) {
  nlohmann::json out = {{"lesson", l.name}, {"title", l.title}, {"file", l.file}, {"steps", nlohmann::json::array()}};
  for (size_t i = 0; i < steps.size(); ++i) {
    const viewer::LessonStep& s = l.steps[i];
    nlohmann::json step = {{"step", i + 1},
                           {"caption", viewer::filled_caption(s.caption, steps[i].numbers)},
                           {"tab", s.tab},
                           {"numbers", steps[i].numbers},
                           {"commands", steps[i].commands},
                           {"facts", steps[i].facts},
                           {"seconds", steps[i].seconds}};
    nlohmann::json panels = nlohmann::json::array();
    for (const StepPanel& p : steps[i].panels) panels.push_back(step_file(i, p.role));
    step["panels"] = panels;
    if (s.has_callout)
      step["callout"] = {{"value", s.callout.value},
                         {"words", s.callout.words},
                         {"unit", s.callout.unit},
                         {"before", s.callout.before},
                         {"number", steps[i].value ? nlohmann::json(*steps[i].value) : nullptr},
                         {"text", callout_words(l, steps, i)}};
    out["steps"].push_back(step);
  }
  return out;
}
}  // namespace

std::vector<HandoutFile> handout_files(const viewer::Lesson& l, const std::vector<RenderedStep>& steps) {
  std::vector<HandoutFile> files;
  for (size_t i = 0; i < steps.size(); ++i) {
    std::vector<std::pair<std::string, Image8>> slide;
    for (const StepPanel& p : steps[i].panels) {
      files.push_back({step_file(i, p.role), png_bytes(p.image)});
      slide.push_back({p.title, p.image});
    }
    if (slide.size() > 1) files.push_back({step_file(i, "slide"), png_bytes(side_by_side(slide))});
  }
  std::string page = index_html(l, steps), numbers = numbers_json(l, steps).dump(2) + "\n";
  files.push_back({"index.html", std::vector<uint8_t>(page.begin(), page.end())});
  files.push_back({"numbers.json", std::vector<uint8_t>(numbers.begin(), numbers.end())});
  return files;
}

namespace {
// Every scene the steps render, loaded before anything is rendered: a broken one is the lesson's error.
std::vector<std::string> load_scenes(const viewer::Lesson& l, SceneCache& scenes) {
  std::vector<std::string> inputs = {l.file};
  for (size_t i = 0; i < l.steps.size(); ++i) {
    if (l.steps[i].tab != "compare") continue;
    try {
      scenes.get(l.steps[i].scene);
    } catch (const InputError& e) {
      throw InputError(l.file + ": step " + std::to_string(i + 1) + ": field \"scene\": " + e.what());
    }
  }
  std::vector<std::string> files = scenes.input_files();
  inputs.insert(inputs.end(), files.begin(), files.end());
  return inputs;
}
}  // namespace

int write_handout(const viewer::Lesson& lesson, const std::string& out_dir, int threads) {
  SceneCache scenes;
  const std::vector<std::string> inputs = load_scenes(lesson, scenes);
  refuse_folder_onto_input("--out", out_dir, is_handout_file, inputs);
  check_output_dir(out_dir);
  std::vector<RenderedStep> steps;
  for (size_t i = 0; i < lesson.steps.size(); ++i) {
    steps.push_back(render_step(lesson, i, scenes, threads));
    std::fprintf(stderr, "%s: step %zu of %zu in %.2f s\n", lesson.name.c_str(), i + 1, lesson.steps.size(),
                 steps.back().seconds);
  }
  const std::filesystem::path out(out_dir);
  OutputSet set(inputs, {out / ".rastray-lesson.files", is_handout_file});
  set.create_folder(out);
  for (const HandoutFile& f : handout_files(lesson, steps)) set.add(out / f.name, f.bytes);
  set.commit();
  std::printf("wrote %s/index.html, numbers.json and the panels of %zu steps\n", out_dir.c_str(), steps.size());
  return 0;
}

bool is_handout_file(const std::string& name) {
  static const std::regex ours("index\\.html|numbers\\.json|step-[0-9]{2,}-(left|right|diff|page|slide)\\.png");
  return std::regex_match(name, ours);
}

}  // namespace rastray::cli
