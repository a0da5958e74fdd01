// rastray lessons: the lessons in their order. rastray lesson NAME --out DIR: one lesson rendered headless,
// step by step, into a handout (index.html, the panels as PNGs, numbers.json), written all or nothing
// (lesson_handout.h). The handout needs the viewer's pages: a build without the viewer lists, not renders.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/lesson_handout.h"
#include "cli/lessons.h"
#include "cli/option_checks.h"
#include "common/util/errors.h"
#include "rastray/build_features.h"

namespace rastray::cli {

namespace {
struct LessonArgs {
  std::string lesson, out;
  int threads = 0;
  bool json = false;
};

// The lessons that come with rastray; a broken file among them is a warning (unless it is the one asked for).
std::vector<viewer::Lesson> all_lessons(const std::string& wanted, std::vector<LessonProblem>& problems) {
  std::vector<viewer::Lesson> lessons = read_lessons(lessons_folder(), scenes_folder(), RenderOptions{}, problems);
  for (const LessonProblem& p : problems)
    if (p.name != wanted) std::cerr << one_line("warning: " + p.error + " (left out)") << "\n";
  return lessons;
}

int list_lessons(const LessonArgs& a) {
  std::vector<LessonProblem> problems;
  std::vector<viewer::Lesson> lessons = all_lessons("", problems);
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < lessons.size(); ++i) {
    const viewer::Lesson& l = lessons[i];
    if (a.json) {
      nlohmann::json pages = nlohmann::json::array();
      for (const viewer::LessonStep& s : l.steps) pages.push_back(s.tab == "compare" ? s.tab : s.tab + ":" + s.page);
      list.push_back({{"index", i + 1}, {"name", l.name}, {"title", l.title}, {"steps", l.steps.size()}, {"tabs", pages}});
    } else {
      std::printf("%2zu  %-20s %2zu %-5s  %s\n", i + 1, l.name.c_str(), l.steps.size(),
                  l.steps.size() == 1 ? "step" : "steps", l.title.c_str());
    }
  }
  if (a.json) std::cout << list.dump(2) << "\n";
  return 0;
}

// The lesson by name, or an instructor's own file by its path.
viewer::Lesson find_lesson(const std::string& wanted) {
  if (wanted.ends_with(".json") || wanted.find('/') != std::string::npos)
    return read_lesson(wanted, scenes_folder(), RenderOptions{});
  std::vector<LessonProblem> problems;
  std::vector<viewer::Lesson> lessons = all_lessons(wanted, problems);
  for (const LessonProblem& p : problems)
    if (p.name == wanted) throw InputError(p.error);
  std::string names;
  for (viewer::Lesson& l : lessons) {
    if (l.name == wanted) return std::move(l);
    names += (names.empty() ? "" : ", ") + l.name;
  }
  throw InputError("lesson " + wanted + ": no such lesson (expected one of " + names + ", or a lesson file PATH.json)");
}

int run_lesson(const LessonArgs& a) {
  if constexpr (!build::kViewer) {
    find_lesson(a.lesson);  // a bad lesson is still one clear line
    std::cerr << "rastray lesson: this rastray was built without the viewer, which draws the lessons' pages (it needs "
                 "GLFW, Dear ImGui and epoxy when it is configured)\n";
    return 1;
  } else {
    return write_handout(find_lesson(a.lesson), a.out, a.threads);
  }
}
}  // namespace

Command add_lessons(CLI::App& app) {
  auto args = std::make_shared<LessonArgs>();
  CLI::App* sub = app.add_subcommand("lessons", "list the lessons in the lecture's order, with their steps");
  sub->add_flag("--json", args->json, "the list as JSON (name, title, steps, each step's tab)");
  return [sub, args] { return sub->parsed() ? list_lessons(*args) : -1; };
}

Command add_lesson(CLI::App& app) {
  auto args = std::make_shared<LessonArgs>();
  CLI::App* sub = app.add_subcommand(
      "lesson", "render a lesson headless, step by step: an HTML handout with each step's panels and call-out");
  sub->add_option("lesson", args->lesson, "the lesson's name (rastray lessons lists them) or a lesson file PATH.json")
      ->required();
  sub->add_option("--out", args->out, "output folder: index.html, step-NN-*.png, numbers.json")->required();
  sub->add_option("--threads", args->threads, "worker threads (0: all cores)")->check(integer_in(0, kMaxThreads));
  return [sub, args] { return sub->parsed() ? run_lesson(*args) : -1; };
}

}  // namespace rastray::cli
