// Options and helpers the rastray subcommands share: --size, --threads, the variant switches, scenes.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <array>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "renderers/registry.h"
#include "renderers/renderers.h"

namespace rastray::cli {

// Options every rendering subcommand takes.
struct CommonOptions {
  std::string size;  // "WxH", empty: the scene's own
  RenderOptions render;
  std::string ray_triangle = "watertight";
  std::string precision = "double";
  std::string texture_filter = "bilinear";
  std::string edge_functions = "double";
  std::string depth_format = "eye";
  std::string accel = "bvh";
  std::string raster_traversal = "tiles";
  std::string root_finder = "isolate";
  std::string bound = "sphere";
  std::string shadow_offset;  // "bound", "epsilon"; empty: epsilon if epsilon_given, else bound
  bool epsilon_given = false;  // --shadow-epsilon or --shadow-epsilon-fixed on the command line
};
void add_common_options(CLI::App& app, CommonOptions& options);
// --memory-budget SIZE into `budget`, which starts as this machine's default (memory_budget.h); every command
// that loads a scene or renders takes it.
void add_memory_budget_option(CLI::App& app, MemoryBudget& budget);
// Checks the string options and folds them into options.render; throws InputError.
void resolve_common_options(CommonOptions& options);

// --left-set / --right-set KEY=VALUE (each repeatable): one side's options on top of the shared ones, so one
// renderer can run with two settings side by side (keys as the options without "--": shadow-epsilon=0).
struct SideSettings {
  std::vector<std::string> left, right;
};
void add_side_options(CLI::App& app, SideSettings& sides);
// The left and right sides' options: the shared ones with each side's settings applied; throws InputError.
std::array<RenderOptions, 2> side_options(const RenderOptions& shared, const SideSettings& sides);

// "WxH" -> (W, H), refusing sizes that are zero, negative or would not fit in memory (before allocating);
// errors name `option` (--size, --window).
std::pair<int, int> parse_size(const std::string& text, const std::string& option = "--size",
                               const MemoryBudget& budget = {});
// The scene at `path` (empty: the built-in default), resized to --size when given; warnings to stderr. What would
// pass `budget` is refused before it is allocated (the frame of --size before the scene is read).
Scene load_scene_for(const std::string& path, const std::string& size, double& load_s, const MemoryBudget& budget);

// Progress lines on stderr, only when it is a terminal.
void progress(const std::string& message);
// The cost maps' figures per kind ({mean, p99, max, total}) and the work done at no pixel.
nlohmann::json cost_json(const CostMap& cost);
// The summary of one renderer's run for summary.json (with "cost" when the run recorded its cost maps).
nlohmann::json run_json(const RenderRun& run);
// The same, with "settings": where this side's options differ from the shared ones (KEY=VALUE).
nlohmann::json run_json(const RenderRun& run, const RenderOptions& side, const RenderOptions& shared);
// A run's stages on one line: "set-up 1.2 ms · main pass 30.4 ms · ...".
std::string stages_words(const StageTimes& stages);
// Prints a one-screen JSON object (--json) to stdout.
void print_json(const nlohmann::json& j);
// JSON has no infinity: non-finite numbers become the strings "inf", "-inf", "nan".
nlohmann::json finite_json(double v);

}  // namespace rastray::cli
