// rastray check: degenerate triangles, non-manifold edges and self-intersections of a mesh, and the
// pixels the self-intersecting triangles cover (where the two loops' depth ties show in the diff).
#include <cstdio>
#include <memory>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/option_checks.h"
#include "common/scene/mesh_check.h"

namespace rastray::cli {

namespace {
struct CheckArgs {
  std::string mesh, size = "512x512";
  bool json = false;
  int threads = 0;
  MemoryBudget memory;  // --memory-budget
};

// The JSON report: counts are exact; lists that grow as n^2 (pairs) or n (groups) keep their first examples.
nlohmann::json check_json(const CheckArgs& a, const Scene& scene, const MeshCheck& check, size_t covered,
                          size_t on_pairs) {
  auto input = [&](uint32_t t) { return scene.input_index[t]; };  // the face order of the file, as a user looks them up
  nlohmann::json pairs = nlohmann::json::array(), groups = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const auto& p : check.self_intersections) pairs.push_back({input(p[0]), input(p[1])});
  for (const DuplicateGroup& g : check.duplicate_examples) {
    nlohmann::json shown = nlohmann::json::array();
    for (uint32_t t : g.examples) shown.push_back(input(t));
    groups.push_back({{"copies", g.size}, {"triangles", shown}});
  }
  for (const auto& e : check.non_manifold_edges) edges.push_back({e[0], e[1]});
  return {
      {"mesh", a.mesh},
      {"triangles", scene.triangles.size()},
      {"degenerate", check.degenerate},
      {"non_manifold_edges", edges},
      {"self_intersection_count", check.self_intersection_count},
      {"self_intersections", pairs},  // the first kMaxExamplePairs
      {"duplicate_groups", check.duplicate_groups},
      {"duplicate_triangles", check.duplicate_triangles},
      {"duplicates", groups},  // the first kMaxExampleGroups
      {"boundary_edges", check.boundary_edges},
      {"candidate_pairs", check.candidate_pairs},
      {"pairs_examined", check.pairs_examined},
      {"complete", !check.stopped_at_budget},
      {"pixels",
       {{"width", scene.camera.width},
        {"height", scene.camera.height},
        {"covered", covered},
        {"on_self_intersections", on_pairs}}},
  };
}

void print_check(const CheckArgs& a, const Scene& scene, const MeshCheck& check, size_t covered, size_t on_pairs) {
  std::printf(
      "%s: %zu triangles, %zu degenerate, %zu non-manifold edges, %zu self-intersecting pairs, %zu boundary edges\n",
      a.mesh.c_str(), scene.triangles.size(), check.degenerate.size(), check.non_manifold_edges.size(),
      check.self_intersection_count, check.boundary_edges);
  if (check.duplicate_groups > 0)
    std::printf("  %zu triangles are copies of one another, in %zu group(s) of coincident triangles\n",
                check.duplicate_triangles, check.duplicate_groups);
  if (check.stopped_at_budget)
    std::printf("  stopped after %llu box pairs (the limit): the counts are lower bounds\n",
                static_cast<unsigned long long>(check.pairs_examined));
  if (check.self_intersection_count > 0 || check.duplicate_groups > 0)
    std::printf("  self-intersecting%s triangles cover %zu of %zu covered pixels at %dx%d\n",
                check.duplicate_groups > 0 ? " and coincident" : "", on_pairs, covered, scene.camera.width,
                scene.camera.height);
  for (size_t i = 0; i < check.self_intersections.size() && i < 10; ++i)
    std::printf("  triangles %u and %u intersect\n", scene.input_index[check.self_intersections[i][0]],
                scene.input_index[check.self_intersections[i][1]]);
  if (check.self_intersection_count > 10) std::printf("  and %zu more pairs\n", check.self_intersection_count - 10);
  for (size_t i = 0; i < check.duplicate_examples.size() && i < 10; ++i) {
    const DuplicateGroup& g = check.duplicate_examples[i];
    std::printf("  %zu copies of triangle %u\n", g.size, scene.input_index[g.examples[0]]);
  }
  if (check.duplicate_groups > 10) std::printf("  and %zu more groups of copies\n", check.duplicate_groups - 10);
}

// The raycaster's visibility with one triangle of each group of copies: copies cover the same pixels with
// the same verdict, and 5 000 of them would cost every ray 5 000 tests. Returns the pixels showing an
// involved triangle; `covered` gets all covered pixels (the same with or without the copies).
size_t pixels_on_involved(const Scene& scene, const MeshCheck& check, int threads, const MemoryBudget& memory,
                          size_t& covered) {
  std::vector<uint32_t> original;  // drawn triangle -> scene triangle
  for (uint32_t t = 0; t < scene.triangles.size(); ++t)
    if (check.first_copy[t] == t) original.push_back(t);
  Scene drawn;
  if (check.duplicate_groups > 0) {  // a copy of the scene only when there are copies to leave out
    drawn = scene;
    drawn.triangles.clear();
    for (uint32_t t : original) drawn.triangles.push_back(scene.triangles[t]);
  }
  RenderOptions options;
  options.threads = threads;
  options.memory = memory;
  RenderRun run = render_with("raytrace", check.duplicate_groups > 0 ? drawn : scene, options);
  covered = run.frame.covered_count();
  size_t on = 0;
  for (uint32_t p : run.frame.prim)
    on += p < original.size() && check.involved[original[p]];  // spheres are past the triangles
  return on;
}

int run_check(CheckArgs& a) {
  double load_s = 0;
  Scene scene = load_scene_for(a.mesh, a.size, load_s, a.memory);
  MeshCheck check = check_mesh(scene);

  size_t covered = 0;
  size_t on_pairs = pixels_on_involved(scene, check, a.threads, a.memory, covered);

  bool clean = check.degenerate.empty() && check.non_manifold_edges.empty() && check.self_intersection_count == 0 &&
               check.duplicate_groups == 0;
  if (a.json) {
    nlohmann::json j = check_json(a, scene, check, covered, on_pairs);
    j["clean"] = clean;
    print_json(j);
  } else {
    print_check(a, scene, check, covered, on_pairs);
  }
  return clean ? 0 : 1;
}
}  // namespace

Command add_check(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check",
                                     "report degenerate triangles, non-manifold edges and self-intersections "
                                     "(exit 0 clean, 1 problems found, 2 bad input)");
  sub->add_option("mesh", args->mesh, "a mesh (.obj, .ply, .stl, .off, .gltf, .glb) or a .json scene")->required();
  sub->add_option("--size", args->size, "image size for the pixel count (default 512x512)");
  sub->add_option("--threads", args->threads, "worker threads (default 0: all cores)")
      ->check(integer_in(0, kMaxThreads));
  add_memory_budget_option(*sub, args->memory);
  sub->add_flag("--json", args->json, "print the report as JSON");
  return [sub, args] { return sub->parsed() ? run_check(*args) : -1; };
}

}  // namespace rastray::cli
