// rastray check: degenerate triangles, non-manifold edges and self-intersections of a mesh, and the
// pixels the self-intersecting triangles cover (where the two loops' depth ties show in the diff).
#include <cstdio>
#include <memory>
#include <set>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/option_checks.h"
#include "common/mesh_check.h"

namespace rastray::cli {

namespace {
struct CheckArgs {
  std::string mesh, size = "512x512";
  bool json = false;
  int threads = 0;
};

int run_check(CheckArgs& a) {
  double load_s = 0;
  Scene scene = load_scene_for(a.mesh, a.size, load_s);
  MeshCheck check = check_mesh(scene);

  // Which pixels show a self-intersecting triangle (the raycaster's visibility, no shading needed).
  std::set<uint32_t> involved;
  for (const auto& pair : check.self_intersections) involved.insert(pair.begin(), pair.end());
  RenderOptions options;
  options.threads = a.threads;
  RenderRun run = render_with("raytrace", scene, options);
  size_t on_pairs = 0;
  for (uint32_t p : run.frame.prim) on_pairs += p != kNoPrim && involved.count(p);

  nlohmann::json j = {
      {"mesh", a.mesh},
      {"triangles", scene.triangles.size()},
      {"degenerate", check.degenerate},
      {"non_manifold_edges", nlohmann::json::array()},
      {"self_intersections", nlohmann::json::array()},
      {"boundary_edges", check.boundary_edges},
      {"candidate_pairs", check.candidate_pairs},
      {"pixels", {{"width", scene.camera.width}, {"height", scene.camera.height},
                  {"covered", run.frame.covered_count()}, {"on_self_intersections", on_pairs}}},
  };
  for (const auto& e : check.non_manifold_edges) j["non_manifold_edges"].push_back({e[0], e[1]});
  // Triangles by their number in the input (the face order of the file), as a user would look them up.
  for (const auto& p : check.self_intersections)
    j["self_intersections"].push_back({scene.input_index[p[0]], scene.input_index[p[1]]});
  bool clean = check.degenerate.empty() && check.non_manifold_edges.empty() && check.self_intersections.empty();
  j["clean"] = clean;
  if (a.json) {
    print_json(j);
  } else {
    std::printf("%s: %zu triangles, %zu degenerate, %zu non-manifold edges, %zu self-intersecting pairs, %zu boundary edges\n",
                a.mesh.c_str(), scene.triangles.size(), check.degenerate.size(), check.non_manifold_edges.size(),
                check.self_intersections.size(), check.boundary_edges);
    if (!check.self_intersections.empty())
      std::printf("  self-intersecting triangles cover %zu of %zu covered pixels at %dx%d\n", on_pairs,
                  run.frame.covered_count(), scene.camera.width, scene.camera.height);
    for (size_t i = 0; i < check.self_intersections.size() && i < 10; ++i)
      std::printf("  triangles %u and %u intersect\n", scene.input_index[check.self_intersections[i][0]],
                  scene.input_index[check.self_intersections[i][1]]);
  }
  return clean ? 0 : 1;
}
}  // namespace

Command add_check(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check", "report degenerate triangles, non-manifold edges and self-intersections "
                                              "(exit 0 clean, 1 problems found, 2 bad input)");
  sub->add_option("mesh", args->mesh, "an .obj mesh or a .json scene")->required();
  sub->add_option("--size", args->size, "image size for the pixel count (default 512x512)");
  sub->add_option("--threads", args->threads, "worker threads (default 0: all cores)")->check(integer_in(0, kMaxThreads));
  sub->add_flag("--json", args->json, "print the report as JSON");
  return [sub, args] { return sub->parsed() ? run_check(*args) : -1; };
}

}  // namespace rastray::cli
