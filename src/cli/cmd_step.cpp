// rastray step: a loop run as a cursor. The frame after K outer and J inner iterations (or N tests), a
// numbered sequence of frames (and an animated GIF), or two loops side by side at the same cost.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/option_checks.h"
#include "cli/output_dir.h"
#include "cli/step_trace.h"
#include "common/image/compose.h"
#include "common/image/cost_image.h"
#include "common/image/frame_limits.h"
#include "common/image/gif_writer.h"
#include "common/image/image_io.h"
#include "common/step/cursor_overlay.h"
#include "common/step/loop_events.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "renderers/loop_cursors.h"

namespace rastray::cli {

namespace {

struct StepArgs {
  std::string scene, renderer, left, right, out, frames, gif, trace, unit, trace_keep = "last", left_trace;
  uint64_t outer = 0, inner = 0, work = 0, every = 0;
  size_t trace_limit = 100000;
  int zoom = 1, delay = 10, max_frames = 1000;
  bool json = false, plain = false, cost = false;
  CommonOptions common;
};

std::unique_ptr<LoopCursor> make_cursor(const std::string& name, const Scene& scene, const RenderOptions& options) {
  const RendererEntry* entry = find_renderer(name);
  if (entry && entry->make_cursor) return entry->make_cursor(scene, options);
  if (name == "gl") throw InputError("renderer 'gl': OpenGL draws in one call, it has no loop to step through");
  std::vector<std::string_view> steppable;
  for (const RendererEntry& e : renderer_table())
    if (e.make_cursor) steppable.push_back(e.name);
  std::string list;
  for (size_t i = 0; i < steppable.size(); ++i)
    list += (i == 0 ? "" : i + 1 == steppable.size() ? " or " : ", ") + std::string(steppable[i]);
  throw InputError("unknown renderer '" + name + "': expected " + list);
}

StepUnit parse_unit(const std::string& unit) {
  if (unit == "inner") return StepUnit::Inner;
  if (unit == "outer") return StepUnit::Outer;
  if (unit == "block" || unit == "row" || unit == "tile") return StepUnit::Block;
  throw InputError("--unit " + unit + ": expected inner, outer, block (row or tile) or work");
}

const char* phase_name(CursorPhase p) {
  return p == CursorPhase::Loop ? "loop" : p == CursorPhase::Finish ? "finish" : "done";
}

using Json = nlohmann::ordered_json;  // fields in the order written: the state reads top-down

Json optional_number(double v) { return std::isnan(v) ? Json(nullptr) : Json(finite_json(v)); }

Json state_json(const LoopCursor& c) {
  CursorPosition p = c.position();
  const LastTest& t = c.last_test();
  const Counters& k = c.frame().counters;
  Json last = {{"performed", t.performed}};
  if (t.performed) {
    if (t.node_entered)
      last["node_entered"] = *t.node_entered;
    else
      last["covered"] = t.covered;
    if (t.depth_passed) last["depth_passed"] = *t.depth_passed;
    last["t"] = optional_number(t.t);
    last["depth"] = optional_number(t.depth);
  }
  Json j = {
      {"renderer", c.loop()},
      {"phase", phase_name(p.phase)},
      {"outer", p.outer},
      {"outer_total", p.outer_total},
      {"inner", p.inner},
      {"inner_total", p.inner_total},
      {"prim", p.prim == kNoPrim ? Json(nullptr) : Json(p.prim)},
      {"pixel", p.x >= 0 ? Json::array({p.x, p.y}) : Json(nullptr)},
      {"last_test", last},
      {"work", c.work()},
      {"covered", c.frame().covered_count()},
      {"counters",
       {{"intersection_tests", k.intersection_tests},
        {"depth_tests_passed", k.depth_tests_passed},
        {"depth_tests_failed", k.depth_tests_failed},
        {"shadow_rays", k.shadow_rays},
        {"bvh_nodes_visited", k.bvh_nodes_visited},
        {"triangles_setup", k.triangles_setup},
        {"triangles_culled", k.triangles_culled},
        {"block_tests", k.block_tests}}},
  };
  if (p.triangle >= 0) j["triangle"] = p.triangle;
  if (p.node >= 0) j["node"] = p.node;
  if (p.box_x1 >= p.box_x0) j["box"] = {p.box_x0, p.box_y0, p.box_x1, p.box_y1};
  return j;
}

// The room for a caption above a panel (side_by_side pads its label by 4 px a side, font scale 1 below 400 rows).
int caption_width(const LoopCursor& c, const StepArgs& a) {
  int height = c.frame().height * a.zoom;
  return height < 400 ? c.frame().width * a.zoom - 8 : 0;
}

// --cost: the work each pixel has cost so far, on a log scale up to `max`, with its colour bar.
Image8 cost_panel(const LoopCursor& c, uint32_t max) {
  const CostMap& cost = c.frame().cost;
  return cost_image(total_cost(cost), cost.width, cost.height, std::max<uint32_t>(max, 1),
                    {total_cost_words(cost), "per pixel so far", "(log scale)"});
}
uint32_t cost_max(const LoopCursor& c) { return cost_figures(total_cost(c.frame().cost)).max; }

// Step's pictures keep one size from frame to frame (a GIF's frames must agree): captions clip to their panel.
constexpr CaptionFit kStepCaptions = CaptionFit::ClipToPanel;

// The picture of one cursor: its frame with the overlay under a caption, or the bare frame (--plain); with
// --cost, its cost so far instead.
Image8 picture(const LoopCursor& c, const StepArgs& a) {
  if (a.cost) return side_by_side({{cursor_caption(c, caption_width(c, a)), cost_panel(c, cost_max(c))}}, kStepCaptions);
  if (a.plain) return encode_srgb(c.frame());
  return side_by_side({{cursor_caption(c, caption_width(c, a)), cursor_image(c, a.zoom)}}, kStepCaptions);
}

Image8 pair_picture(const LoopCursor& left, const LoopCursor& right, const StepArgs& a) {
  if (a.cost) {  // one scale for both, so a colour is the same count on each side
    const uint32_t max = std::max(cost_max(left), cost_max(right));
    return side_by_side({{cursor_caption(left, caption_width(left, a)), cost_panel(left, max)},
                         {cursor_caption(right, caption_width(right, a)), cost_panel(right, max)}},
                        kStepCaptions);
  }
  if (a.plain)
    return side_by_side({{left.loop(), encode_srgb(left.frame())}, {right.loop(), encode_srgb(right.frame())}},
                        kStepCaptions);
  return side_by_side({{cursor_caption(left, caption_width(left, a)), cursor_image(left, a.zoom)},
                       {cursor_caption(right, caption_width(right, a)), cursor_image(right, a.zoom)}},
                      kStepCaptions);
}

// The frames FrameSink writes into --frames, and the only files there it ever removes.
bool is_frame_name(const std::string& name) {
  static const std::regex ours("frame_[0-9]{5}\\.png");
  return std::regex_match(name, ours);
}

// Writes the frames into DIR and/or one GIF as one result set (common/util/output_set.h): the folder and the
// GIF end up all new, or all as they were. Frames of the previous run into DIR that this one does not
// write again are removed when the set is committed, and only those: the set's manifest lists them, and
// a file rastray did not write is never touched.
class FrameSink {
 public:
  FrameSink(const StepArgs& a, const std::vector<std::string>& inputs) : args_(a), set_(inputs, frames_manifest(a)) {
    if (!a.frames.empty()) set_.create_folder(a.frames);
  }
  void add(const Image8& image, bool last) {
    if (!args_.frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", count_);
      set_.add(frames_dir() / name, png_bytes(image));
    }
    if (!args_.gif.empty()) {
      if (!gif_) gif_ = std::make_unique<GifEncoder>(image.width, image.height, gif_colors());
      gif_->add_frame(image, last ? std::max(args_.delay, 200) : args_.delay);  // the end is held two seconds
    }
    ++count_;
  }
  void close() {
    if (gif_) set_.add(args_.gif, gif_->finish());
    set_.commit();
  }
  int count() const { return count_; }

 private:
  std::filesystem::path frames_dir() const { return args_.frames; }
  static SetManifest frames_manifest(const StepArgs& a) {
    if (a.frames.empty()) return {};
    return {std::filesystem::path(a.frames) / ".rastray-frames.files", is_frame_name};
  }
  static std::vector<glm::u8vec3> gif_colors() {
    std::vector<glm::u8vec3> c = overlay_colors();
    c.insert(c.end(), {{255, 255, 255}, {24, 24, 24}, {64, 64, 64}});  // side_by_side's label, band and gap
    return c;
  }
  const StepArgs& args_;
  OutputSet set_;
  std::unique_ptr<GifEncoder> gif_;
  int count_ = 0;
};

TraceStep trace_step(const StepArgs& a) { return {a.left_trace, a.renderer, a.out, a.outer, a.inner, a.zoom, a.json}; }

void check_args(StepArgs& a) {
  resolve_common_options(a.common);
  if (!a.left_trace.empty() && (!a.left.empty() || !a.frames.empty() || !a.gif.empty() || !a.trace.empty() || a.work))
    throw InputError(
        "--left-trace: one frame at --outer/--inner beside --renderer (no --left, --frames, --gif, --trace, --work)");
  a.common.render.cost_map = a.cost;
  bool pair = !a.left.empty() || !a.right.empty();
  bool sequence = !a.frames.empty() || !a.gif.empty();
  if (pair && (a.left.empty() || a.right.empty())) throw InputError("--left and --right: give both (or --renderer)");
  if (pair == !a.renderer.empty())
    throw InputError("give --renderer R, or --left R --right R for two loops in lockstep");
  if (!a.out.empty() && std::filesystem::path(a.out).extension() != ".png")
    throw InputError("--out " + a.out + ": expected a .png file name");
  if (!a.gif.empty() && std::filesystem::path(a.gif).extension() != ".gif")
    throw InputError("--gif " + a.gif + ": expected a .gif file name");
  if (sequence && a.every == 0) throw InputError("--frames/--gif: give --every N (a frame every N steps)");
  if (!sequence && a.every > 0) throw InputError("--every: needs --frames DIR or --gif FILE");
  if (sequence && (a.outer || a.inner || a.work))
    throw InputError("--frames/--gif run from the start: --outer, --inner and --work are for one frame");
  if (pair && (a.outer || a.inner)) throw InputError("--left/--right advance by --work N (tests), not --outer/--inner");
  if (pair && !a.trace.empty()) throw InputError("--trace: one loop at a time (use --renderer)");
  if (pair && !a.unit.empty() && a.unit != "work") throw InputError("--left/--right step by work: --unit must be work");
  if (!a.unit.empty() && a.unit != "work") parse_unit(a.unit);
  if (!sequence && a.out.empty() && !a.json && a.trace.empty())
    throw InputError("nothing to write: give --out, --json, --trace, --frames or --gif");
  if (a.trace_keep != "first" && a.trace_keep != "last") throw InputError("--trace-keep: expected first or last");
  if (a.common.render.samples_per_pixel != 1)
    throw InputError(
        "--spp: the loops step at pixel centres, one sample a pixel (supersampling is a pass around them)");
  if (!a.left_trace.empty()) check_trace_step(trace_step(a));
}

// Advances by one frame's worth: `every` units, or `every` more tests.
void advance_frame(LoopCursor& c, const StepArgs& a) {
  if (a.unit == "work")
    c.advance_to_work(c.work() + a.every);
  else
    c.advance(parse_unit(a.unit.empty() ? "outer" : a.unit), a.every);
}

int run_sequence(StepArgs& a, const Scene& scene) {
  FrameSink sink(a, scene.input_files);
  Json j;
  std::unique_ptr<LoopCursor> left = make_cursor(a.left.empty() ? a.renderer : a.left, scene, a.common.render);
  std::unique_ptr<LoopCursor> right = a.right.empty() ? nullptr : make_cursor(a.right, scene, a.common.render);
  auto all_done = [&] { return left->done() && (!right || right->done()); };
  auto draw = [&] { return right ? pair_picture(*left, *right, a) : picture(*left, a); };
  sink.add(draw(), false);
  bool cut_short = false;
  while (!all_done()) {
    if (sink.count() + 1 >= a.max_frames) {  // keep the last slot for the end
      left->advance(StepUnit::End);
      if (right) right->advance(StepUnit::End);
      cut_short = true;
    } else if (right) {
      uint64_t target = std::max(left->work(), right->work()) + a.every;  // the same cost for both loops
      left->advance_to_work(target);
      right->advance_to_work(target);
    } else {
      advance_frame(*left, a);
    }
    sink.add(draw(), all_done());
  }
  sink.close();
  if (cut_short)
    std::cerr << "warning: stopped after " << a.max_frames - 1 << " frames and jumped to the end; use a larger --every"
              << " (or --max-frames)\n";
  j = {{"frames", sink.count()}, {"cut_short", cut_short}};
  if (!a.frames.empty()) j["dir"] = a.frames;
  if (!a.gif.empty()) j["gif"] = a.gif;
  j["final"] = right ? Json{{"left", state_json(*left)}, {"right", state_json(*right)}} : state_json(*left);
  if (a.json)
    std::cout << j.dump(2) << std::endl;
  else
    std::cout << "wrote " << sink.count() << " frames" << (a.frames.empty() ? "" : " to " + a.frames)
              << (a.gif.empty() ? "" : (a.frames.empty() ? " to " : " and ") + a.gif) << "\n";
  return 0;
}

int run_pair(StepArgs& a, const Scene& scene) {
  std::unique_ptr<LoopCursor> left = make_cursor(a.left, scene, a.common.render);
  std::unique_ptr<LoopCursor> right = make_cursor(a.right, scene, a.common.render);
  left->advance_to_work(a.work);
  right->advance_to_work(a.work);
  if (!a.out.empty()) {
    OutputSet set(scene.input_files);
    set.add(a.out, png_bytes(pair_picture(*left, *right, a)));
    set.commit();
  }
  Json j = {{"work", a.work}, {"left", state_json(*left)}, {"right", state_json(*right)}};
  if (a.json)
    std::cout << j.dump(2) << std::endl;
  else if (!a.out.empty())
    std::cout << "wrote " << a.out << "\n";
  return 0;
}

int run_single(StepArgs& a, const Scene& scene) {
  std::unique_ptr<LoopCursor> cursor = make_cursor(a.renderer, scene, a.common.render);
  std::unique_ptr<EventTrace> trace;
  if (!a.trace.empty()) {
    trace = std::make_unique<EventTrace>(a.trace_limit,
                                         a.trace_keep == "first" ? EventTrace::Keep::First : EventTrace::Keep::Last);
    cursor->set_trace(trace.get());
  }
  cursor->advance(StepUnit::Outer, a.outer);
  cursor->advance(StepUnit::Inner, a.inner);
  if (a.work) cursor->advance_to_work(a.work);
  OutputSet set(scene.input_files);  // the frame and the trace: both new, or both as they were
  if (!a.out.empty()) set.add(a.out, png_bytes(picture(*cursor, a)));
  if (trace) set.add(a.trace, events_jsonl(*trace));
  set.commit();
  Json j = state_json(*cursor);
  if (trace) j["events"] = {{"kept", trace->events().size()}, {"seen", trace->seen()}, {"dropped", trace->dropped()}};
  if (a.json)
    std::cout << j.dump(2) << std::endl;
  else if (!a.out.empty() || trace)
    std::cout << cursor_caption(*cursor) << "; wrote "
              << (a.out.empty() ? a.trace : a.out + (trace ? " and " + a.trace : "")) << "\n";
  return 0;
}

// What the loaded scene makes of the arguments: a zoomed picture that fits in memory, no output onto an input.
void check_against_scene(const StepArgs& a, const Scene& scene) {
  if (!a.plain) {
    long long panels = a.left.empty() && a.left_trace.empty() ? 1 : 2;  // side by side: the width of both
    long long w = panels * scene.camera.width * a.zoom, h = (long long)scene.camera.height * a.zoom;
    if (w > kMaxImageSide || h > kMaxImageSide || uint64_t(w * h) > kMaxImagePixels)
      throw InputError("--zoom " + std::to_string(a.zoom) + ": the picture would be " + std::to_string(w) + "x" +
                       std::to_string(h) + ", over the limit of sides up to " + std::to_string(kMaxImageSide) +
                       " and " + std::to_string(kMaxImagePixels) + " pixels in all (use a smaller --zoom or --size)");
  }
  refuse_folder_onto_input("--frames", a.frames, is_frame_name, scene.input_files);
  for (const auto& [option, path] :
       {std::pair{"--out", a.out}, std::pair{"--gif", a.gif}, std::pair{"--trace", a.trace}})
    refuse_output_onto_input(option, path, scene.input_files);
}

// Every output path is checked before the scene is loaded: a bad one costs nothing and says what is wrong.
void check_output_paths(const StepArgs& a) {
  if (!a.frames.empty()) check_output_dir(a.frames);
  for (const std::string* file : {&a.out, &a.gif, &a.trace})
    if (!file->empty()) check_output_file(*file);
}

int run_step(StepArgs& a) {
  check_args(a);
  check_output_paths(a);
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.common.size, load_s, a.common.render.memory);
  check_against_scene(a, scene);
  if (!a.left_trace.empty()) return run_trace_step(trace_step(a), scene, a.common.render);
  if (!a.frames.empty() || !a.gif.empty()) return run_sequence(a, scene);
  if (!a.left.empty()) return run_pair(a, scene);
  return run_single(a, scene);
}

}  // namespace

Command add_step(CLI::App& app) {
  auto args = std::make_shared<StepArgs>();
  CLI::App* sub =
      app.add_subcommand("step", "run a loop step by step: a frame, a sequence of frames, or two in lockstep");
  sub->add_option("scene", args->scene, "scene .json or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb; default: the built-in scene)");
  sub->add_option("--renderer", args->renderer, "the loop: raster, raster-naive, raytrace or raytrace-naive");
  sub->add_option("--left", args->left, "lockstep: the loop on the left");
  sub->add_option("--right", args->right, "lockstep: the loop on the right");
  sub->add_option(
      "--left-trace", args->left_trace,
      "a student's trace.jsonl, replayed beside --renderer (raster-naive or raytrace-naive) at --outer/--inner");
  sub->add_option("--outer", args->outer, "outer iterations first (triangles, or pixels)")
      ->check(integer_in(0, kMaxSteps));
  sub->add_option("--inner", args->inner,
                  "then inner iterations (pixels of a triangle, or primitives/BVH nodes of a pixel)")
      ->check(integer_in(0, kMaxSteps));
  sub->add_option("--work", args->work, "advance until this many tests are done (both loops, with --left/--right)")
      ->check(integer_in(0, kMaxSteps));
  sub->add_option("--out", args->out, "the frame as PNG: current triangle outlined, current pixel marked");
  sub->add_option("--trace", args->trace, "write the loop's events as JSON lines");
  sub->add_option("--trace-limit", args->trace_limit, "keep at most this many events (default 100000)")
      ->check(integer_in(0, kMaxTraceEvents));
  sub->add_option("--trace-keep", args->trace_keep, "first or last (default): which events the limit keeps");
  sub->add_option("--frames", args->frames, "write numbered PNG frames (frame_00000.png, ...) into this folder");
  sub->add_option("--gif", args->gif, "assemble the frames into an animated GIF");
  sub->add_option("--every", args->every, "a frame every N steps (of --unit)")->check(integer_in(0, kMaxSteps));
  sub->add_option("--unit", args->unit, "outer (default), inner, block (a row or tile), or work (tests)");
  sub->add_option("--delay", args->delay, "GIF frame time in hundredths of a second (default 10)")
      ->check(integer_in(1, 6000));
  sub->add_option("--max-frames", args->max_frames, "at most this many frames, the last one the end (default 1000)")
      ->check(integer_in(2, 1000000));
  sub->add_option("--zoom", args->zoom, "draw each pixel as ZxZ (default 1)")->check(integer_in(1, 64));
  sub->add_flag("--plain", args->plain, "the bare frame: no outline, marker or caption");
  sub->add_flag("--cost", args->cost,
                "show the work each pixel has cost so far (log scale) instead of the image, in every frame");
  sub->add_flag("--json", args->json, "print the cursor's state as JSON");
  add_common_options(*sub, args->common);
  return [sub, args] { return sub->parsed() ? run_step(*args) : -1; };
}

}  // namespace rastray::cli
