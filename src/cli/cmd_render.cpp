// rastray render: one renderer, one image (and optionally its depth and its cost map).
#include <cmath>
#include <iostream>
#include <memory>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/output_dir.h"
#include "common/image/cost_image.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"

namespace rastray::cli {

namespace {
struct RenderArgs {
  std::string scene, renderer = "raster", out, depth, cost;
  bool json = false;
  CommonOptions common;
};

// --cost: the run's work per pixel, on its own log scale (gl counts nothing per pixel: a black map).
Image8 cost_picture(const RenderRun& run) {
  const CostMap& cost = run.frame.cost;
  std::vector<uint32_t> total = total_cost(cost);
  const CostFigures f = cost_figures(total);
  return cost_image(total, cost.width, cost.height, f.max,
                    {run.renderer, total_cost_words(cost), "per pixel (log scale)",
                     "mean " + std::to_string(int(std::lround(f.mean))) + ", max " + std::to_string(f.max)});
}

int run_render(RenderArgs& a) {
  resolve_common_options(a.common);
  renderer_named(a.renderer);  // an unknown name is refused before the scene is read
  std::filesystem::path out(a.out);
  if (out.extension() != ".png") throw InputError("--out " + a.out + ": expected a .png file name");
  if (!a.depth.empty()) {
    std::string ext = std::filesystem::path(a.depth).extension().string();
    if (ext != ".pfm" && ext != ".exr") throw InputError("--depth " + a.depth + ": expected a .pfm or .exr file name");
  }
  if (!a.cost.empty() && std::filesystem::path(a.cost).extension() != ".png")
    throw InputError("--cost " + a.cost + ": expected a .png file name");
  a.common.render.cost_map = !a.cost.empty();
  // The outputs' folders are checked before rendering: a run that cannot write one of them writes none.
  check_output_file(out);
  if (!a.depth.empty()) check_output_file(a.depth);
  if (!a.cost.empty()) check_output_file(a.cost);
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.common.size, load_s, a.common.render.memory);
  refuse_output_onto_input("--out", a.out, scene.input_files);
  refuse_output_onto_input("--depth", a.depth, scene.input_files);
  refuse_output_onto_input("--cost", a.cost, scene.input_files);
  progress("rendering: " + a.renderer);
  RenderRun run = render_with(a.renderer, scene, a.common.render);
  OutputSet set(scene.input_files);  // the image and its depth: both new, or (a full disk, Ctrl-C) both as they were
  set.add(out, png_bytes(encode_srgb(run.frame)));
  if (!a.depth.empty()) set.add(a.depth, depth_bytes(a.depth, depth_image(run.frame)));
  if (!a.cost.empty()) set.add(a.cost, png_bytes(cost_picture(run)));
  set.commit();
  nlohmann::json j = run_json(run);
  j["scene"] = a.scene;
  j["width"] = scene.camera.width;
  j["height"] = scene.camera.height;
  j["load_s"] = load_s;
  if (a.json)
    print_json(j);
  else
    std::cout << a.renderer << ": " << run.time_s << " s, " << run.frame.covered_count() << " pixels covered; wrote "
              << a.out << (a.depth.empty() ? "" : " and " + a.depth) << (a.cost.empty() ? "" : " and " + a.cost)
              << "\n";
  return 0;
}
}  // namespace

Command add_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "render a scene with one renderer");
  sub->add_option("scene", args->scene, "scene .json or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb)")->required();
  sub->add_option("--renderer", args->renderer, "raster, raster-naive, raytrace, raytrace-naive or gl");
  sub->add_option("--out", args->out, "output PNG")->required();
  sub->add_option("--depth", args->depth, "also write eye-space depth (.pfm or .exr)");
  sub->add_option("--cost", args->cost,
                  "also write the work spent per pixel (.png, log scale); --json then gives its figures");
  sub->add_flag("--json", args->json, "print the run as JSON");
  add_common_options(*sub, args->common);
  return [sub, args] { return sub->parsed() ? run_render(*args) : -1; };
}

}  // namespace rastray::cli
