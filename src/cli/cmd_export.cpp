// rastray export: the scene flattened to what a student's own loops need (cli/grade/scene_export.h,
// docs/grading.md).
#include <iostream>
#include <memory>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/grade/scene_export.h"
#include "cli/input_identity.h"
#include "cli/output_dir.h"
#include "common/util/errors.h"

namespace rastray::cli {

namespace {

struct ExportArgs {
  std::string scene, out, size;
  MemoryBudget memory{};
};

int run_export(const ExportArgs& a) {
  check_output_dir(a.out);
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.size, load_s, a.memory);
  grade::check_exportable(scene, a.scene);
  const std::filesystem::path out(a.out);
  for (const char* name : {"scene.json", "scene.txt"})
    refuse_output_onto_input("--out", (out / name).string(), scene.input_files);
  grade::write_export(scene, out, scene.input_files);
  std::cout << "exported " << scene.triangles.size() << " triangles, " << scene.spheres.size() << " spheres, "
            << scene.lights.size() << " lights at " << scene.camera.width << "x" << scene.camera.height << " to "
            << a.out << "\n";
  return 0;
}

}  // namespace

Command add_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export", "write the scene as a student's program reads it (JSON and text)");
  sub->add_option("scene", args->scene, "scene .json or a bare mesh")->required();
  sub->add_option("--out", args->out, "output folder: scene.json, scene.txt, texture_K.pfm")->required();
  sub->add_option("--size", args->size, "image size WxH (default: the scene's camera)");
  add_memory_budget_option(*sub, args->memory);
  return [sub, args] { return sub->parsed() ? run_export(*args) : -1; };
}

}  // namespace rastray::cli
