#include "cli/lesson_render.h"

#include <chrono>
#include <cstdio>

#include "cli/lesson_images.h"
#include "common/scene/load/scene_loader.h"
#include "common/shading/option_settings.h"
#include "common/step/cursor_overlay.h"
#include "common/util/errors.h"
#include "compare/mismatch.h"
#include "rastray/build_features.h"
#include "renderers/renderers.h"
#include "renderers/side_description.h"
#include "viewer/lesson_headless.h"
#include "viewer/lesson_numbers.h"

namespace rastray::cli {

namespace {
constexpr int kPageWidth = 1280, kPageHeight = 720;  // a lab page as the viewer shows it, a slide's shape

// A path as the handout shows it and a command takes it: relative to the source folder when inside it.
std::string shown_path(const std::string& path) {
  const std::string root = std::string(build::kSourceDir) + "/";
  return path.starts_with(root) ? path.substr(root.size()) : path;
}

// The scene as the viewer renders the step: its camera turned as CompareTab::turn_camera turns it (180
// degrees across the loaded scene's height), at the step's frame size.
Scene step_scene(const viewer::LessonStep& s, SceneCache& scenes) {
  Scene scene = scenes.get(s.scene);
  scene.camera = viewer::lesson_camera(scene.camera, s);
  if (s.width > 0) resize_camera(scene, s.width, s.height);
  return scene;
}

std::string quoted(const std::string& word) {
  return word.find_first_of(" \"'$\\") == std::string::npos ? word : "'" + word + "'";
}

// The side-by-side set-up in words, and the `rastray compare` line with the same settings.
void describe_loops(const viewer::LessonStep& s, const Scene& scene, RenderedStep& out) {
  char size[64];
  std::snprintf(size, sizeof size, "%dx%d", scene.camera.width, scene.camera.height);
  out.facts.push_back("scene " + (s.scene.empty() ? std::string("default (built in)") : shown_path(s.scene)) + ", " +
                      size + " pixels");
  std::vector<std::string> left = s.set, right = s.set;
  left.insert(left.end(), s.left_set.begin(), s.left_set.end());
  right.insert(right.end(), s.right_set.begin(), s.right_set.end());
  auto side = [](const std::string& r, const std::vector<std::string>& set) {
    std::string words;
    for (const std::string& k : set) words += (words.empty() ? " (" : ", ") + k;
    return r + (words.empty() ? "" : words + ")");
  };
  out.facts.push_back("left: " + side(s.left, left) + "; right: " + side(s.right, right));
  if (s.camera_turned()) {
    char turn[96];
    std::snprintf(turn, sizeof turn, "camera turned from the home view: yaw %g, pitch %g degrees, zoom %g clicks",
                  s.camera_yaw, s.camera_pitch, s.camera_zoom);
    out.facts.push_back(turn);
    return;  // the command line has no camera turn: no command gives these numbers
  }
  std::string scene_words = s.scene.empty() ? "" : " " + quoted(shown_path(s.scene));
  std::string size_words = s.width > 0 ? std::string(" --size ") + size : "";
  if (s.step_outer >= 0) {
    if (!s.set.empty() || !s.left_set.empty() || !s.right_set.empty()) return;  // `rastray step` has no --left-set
    const std::string outer = std::to_string(s.step_outer);
    out.commands.push_back("rastray step" + scene_words + size_words + " --renderer " + s.left + " --outer " + outer +
                           " --json");
    if (!s.lockstep)
      out.commands.push_back("rastray step" + scene_words + size_words + " --renderer " + s.right + " --outer " +
                             outer + " --json");
    else
      out.commands.push_back("rastray step" + scene_words + size_words + " --left " + s.left + " --right " + s.right +
                             " --work " + out.numbers["left"]["step"]["work"].dump() + " --json");
    return;
  }
  std::string cmd = "rastray compare" + scene_words + size_words + " --left " + s.left + " --right " + s.right;
  for (const std::string& k : left) cmd += " --left-set " + quoted(k);
  for (const std::string& k : right) cmd += " --right-set " + quoted(k);
  out.commands.push_back(cmd + " --json");
}

// The probed pixel in words: what each side shows there and, with the referee's classes, who is right.
void describe_probe(const viewer::LessonStep& s, const FrameBuffer& l, const FrameBuffer& r,
                    const MismatchReport* classes, RenderedStep& out) {
  if (s.pin_x < 0) return;
  if (s.pin_x >= l.width || s.pin_y >= l.height)
    throw InputError("field \"probe\": [" + std::to_string(s.pin_x) + ", " + std::to_string(s.pin_y) +
                     "] is outside the " + std::to_string(l.width) + "x" + std::to_string(l.height) + " frame");
  const size_t i = size_t(s.pin_y) * l.width + s.pin_x;
  auto side = [&](const FrameBuffer& f) {
    if (!f.covered(i)) return std::string("nothing");
    char text[96];
    std::snprintf(text, sizeof text, "primitive %u at depth %.6g, %s", f.prim[i], f.depth[i],
                  f.shadowed.empty() || f.shadowed[i] == 0 ? "lit" : "in shadow");
    return std::string(text);
  };
  std::string line = "probe (" + std::to_string(s.pin_x) + ", " + std::to_string(s.pin_y) + "): left " + side(l) +
                     "; right " + side(r);
  if (classes && classes->pixel[i] != MismatchClass::None)
    line += "; referee: " + std::string(kMismatchNames[size_t(classes->pixel[i])]) + ", " +
            kVerdictNames[size_t(classes->verdict[i])];
  out.facts.push_back(line);
}

void add_loop_panels(const viewer::LessonStep& s, const FrameBuffer& l, const FrameBuffer& r, const Image8& left,
                     const Image8& right, const MismatchReport* classes, int zoom, RenderedStep& out) {
  Image8 diff = enlarged(diff_picture(l, r, s.diff_mode, classes, s.highlight.mismatch_class), zoom);
  Image8 images[3] = {left, right, diff};
  const std::string titles[3] = {
      "left: " + s.left + " (" + s.show_left + ")", "right: " + s.right + " (" + s.show_right + ")",
      "diff: " + s.diff_mode + (s.highlight.mismatch_class.empty() ? "" : ", " + s.highlight.mismatch_class)};
  const char* roles[3] = {"left", "right", "diff"};
  for (int k = 0; k < 3; ++k) {
    add_marks(images[k], zoom, s);
    out.panels.push_back({roles[k], titles[k], std::move(images[k])});
  }
}

// The two loops rendered in full (with the cost maps, as compare renders), the referee's classes, the panels.
void render_loops(const viewer::LessonStep& s, const Scene& scene, int threads, RenderedStep& out) {
  std::array<RenderOptions, 2> options = s.render;
  for (RenderOptions& o : options) o.cost_map = true, o.threads = threads;
  RenderRun l = render_with(s.left, scene, options[0]), r = render_with(s.right, scene, options[1]);
  const SideFacts sides{side_description(s.left, options[0]), side_description(s.right, options[1])};
  MismatchReport classes = classify_mismatches(scene, l.frame, r.frame, sides, threads);
  out.numbers = viewer::compare_numbers(l.frame, r.frame, &classes);
  const uint32_t cost_max = std::max(frame_cost_max(l.frame), frame_cost_max(r.frame));
  const int zoom = slide_zoom(scene.camera.width);
  add_loop_panels(s, l.frame, r.frame, enlarged(loop_picture(l.frame, s.show_left, cost_max), zoom),
                  enlarged(loop_picture(r.frame, s.show_right, cost_max), zoom), &classes, zoom, out);
  describe_probe(s, l.frame, r.frame, &classes, out);
}

// The two loops as stepping cursors, advanced as the viewer's StepSession advances them.
void render_stepping(const viewer::LessonStep& s, const Scene& scene, RenderedStep& out) {
  viewer::step_loops_headless(std::make_shared<const Scene>(scene), s, [&](const LoopCursor* l, const LoopCursor* r) {
    if (!l || !r) throw InputError("field \"step_outer\": both loops must have a stepping cursor (not gl)");
    out.numbers = {{"left", {{"step", viewer::cursor_numbers(*l)}}}, {"right", {{"step", viewer::cursor_numbers(*r)}}}};
    const int zoom = slide_zoom(scene.camera.width);
    add_loop_panels(s, l->frame(), r->frame(), cursor_image(*l, zoom), cursor_image(*r, zoom), nullptr, zoom, out);
    out.facts.push_back("stepping: left " + cursor_caption(*l) + "; right " + cursor_caption(*r));
    describe_probe(s, l->frame(), r->frame(), nullptr, out);
  });
}
}  // namespace

const Scene& SceneCache::get(const std::string& path) {
  auto at = scenes_.find(path);
  if (at == scenes_.end())
    at = scenes_.emplace(path, std::make_unique<Scene>(path.empty() ? default_scene() : load_scene(path))).first;
  return *at->second;
}

std::vector<std::string> SceneCache::input_files() const {
  std::vector<std::string> files;
  for (const auto& [path, scene] : scenes_)
    files.insert(files.end(), scene->input_files.begin(), scene->input_files.end());
  return files;
}

RenderedStep render_step(const viewer::Lesson& lesson, size_t index, SceneCache& scenes, int threads) {
  const viewer::LessonStep& s = lesson.steps[index];
  auto start = std::chrono::steady_clock::now();
  RenderedStep out;
  try {
    if (s.tab == "compare") {
      Scene scene = step_scene(s, scenes);
      if (s.step_outer >= 0)
        render_stepping(s, scene, out);
      else
        render_loops(s, scene, threads, out);
      describe_loops(s, scene, out);
    } else {
      viewer::PageShot shot = viewer::draw_page_headless(s, kPageWidth, kPageHeight, 1.0f);
      out.numbers = {{"lab", shot.numbers}};
      out.facts.push_back((s.tab == "lab" ? "lab:" : "playground:") + s.page + (s.lab_stiff ? " (stiff preset)" : "") +
                          ": " + shot.title);
      out.panels.push_back({"page", shot.title, std::move(shot.image)});
    }
  } catch (const InputError& e) {
    throw InputError(lesson.file + ": step " + std::to_string(index + 1) + ": " + e.what());
  }
  for (const std::string& q : viewer::caption_quantities(s.caption))
    if (!viewer::number_at(out.numbers, q))
      throw InputError(lesson.file + ": step " + std::to_string(index + 1) + ": field \"caption\": \"{" + q +
                       "}\" is not a number of this step" +
                       (s.tab == "lab" ? " (the page shows no number of that name)" : ""));
  if (s.has_callout) {
    out.value = viewer::number_at(out.numbers, s.callout.value);
    out.yes_no = viewer::yes_no_at(out.numbers, s.callout.value);
    if (!out.value)
      throw InputError(lesson.file + ": step " + std::to_string(index + 1) + ": field \"callout\": \"" +
                       s.callout.value + "\" is not a number of this step" +
                       (s.tab == "lab" ? " (the page shows no number of that name)" : ""));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rastray::cli
