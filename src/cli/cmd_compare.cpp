// rastray compare: two renderers on one scene, their images, depths, the diff and a summary;
// with --three-way the GL reference as a third, and the diffs of all three pairs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numeric>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/output_dir.h"
#include "cli/scene_words.h"
#include "common/image/compose.h"
#include "common/shading/option_settings.h"
#include "common/image/cost_image.h"
#include "common/image/heatmap.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "compare/diff.h"
#include "compare/mismatch.h"
#include "compare/mismatch_words.h"
#include "renderers/side_description.h"

namespace rastray::cli {

namespace {
struct CompareArgs {
  std::string scene, left = "raster", right = "raytrace", out = "out";
  bool json = false;
  bool three_way = false;  // also the GL reference, and the three pairwise diffs
  CommonOptions common;
  SideSettings sides;
  std::array<RenderOptions, 2> options;  // left, right: the shared options with --left-set / --right-set
};

// One renderer's output under its role in the file names: "left", "right" or "gl".
struct Side {
  std::string role;
  const RenderRun* run;
};

// --three-way: gl is the third renderer, so it must be available and not already one of the two.
void check_three_way(const CompareArgs& a) {
  if (!a.three_way) return;
  renderer_entry(RendererId::Gl);  // throws the clear "no OSMesa" error
  if (renderer_named(a.left).id == RendererId::Gl || renderer_named(a.right).id == RendererId::Gl)
    throw InputError("--three-way adds gl as the third renderer: choose --left and --right among the others");
}

// The files compare writes into its --out folder.
std::vector<std::string> compare_files(bool three_way) {
  std::vector<std::string> files = {"left.png",         "right.png",      "left_depth.pfm",
                                    "right_depth.pfm",  "depth_diff.png", "mismatch_classes.png",
                                    "side_by_side.png", "left_cost.png",  "right_cost.png",
                                    "summary.json"};
  if (three_way)
    files.insert(files.end(), {"gl.png", "gl_depth.pfm", "depth_diff_left_right.png", "depth_diff_left_gl.png",
                               "depth_diff_right_gl.png", "side_by_side_diffs.png"});
  return files;
}

// Everything one compare produces, stage by stage: render -> compare -> write -> report.
struct CompareResult {
  Scene scene;
  double load_s = 0, write_s = 0;
  double classify_s = 0;  // the mismatch classes with the referee and the exact shadow rays
  RenderRun left, right, gl;  // gl: with --three-way
  DiffReport report;
  MismatchReport classes;
  nlohmann::json pairs = nlohmann::json::array();  // --three-way: each pair's diff
};

// Stage 1 and 2: the scene through both renderers (and gl), then their diff and mismatch classes.
void render_and_compare(const CompareArgs& a, CompareResult& r) {
  progress("rendering left: " + a.left);
  r.left = render_with(a.left, r.scene, a.options[0]);
  progress("rendering right: " + a.right);
  r.right = render_with(a.right, r.scene, a.options[1]);
  if (a.three_way) {
    progress("rendering third: gl");
    r.gl = render_with("gl", r.scene, a.common.render);
  }
  r.report = diff(r.left.frame, r.right.frame);
  auto classify_start = std::chrono::steady_clock::now();
  // What each side is (a rasterizer, a raycaster, gl; its arithmetic): the classes follow from it.
  const SideFacts sides{side_description(a.left, a.options[0]), side_description(a.right, a.options[1])};
  r.classes = classify_mismatches(r.scene, r.left.frame, r.right.frame, sides, a.common.render.threads);
  r.classify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - classify_start).count();
}

// --three-way: the three renderers side by side, and each pair's diff (a - b as the heatmap's sign).
// A side's renderer, with what its --left-set / --right-set changed: "raytrace (shadow-epsilon=0)".
std::string side_name(const CompareArgs& a, int side) {
  std::string words = settings_words(a.options[size_t(side)], a.common.render);
  return (side == 0 ? a.left : a.right) + (words.empty() ? "" : " (" + words + ")");
}

void add_three_way_images(const CompareArgs& a, const std::filesystem::path& out, const Image8& left_png, const Image8& right_png,
                          CompareResult& r, OutputSet& set) {
  Image8 gl_png = encode_srgb(r.gl.frame);
  set.add(out / "gl.png", png_bytes(gl_png));
  set.add(out / "gl_depth.pfm", depth_bytes("gl_depth.pfm", depth_image(r.gl.frame)));
  set.add(out / "side_by_side.png",
          png_bytes(side_by_side(
              {{"left: " + side_name(a, 0), left_png}, {"right: " + side_name(a, 1), right_png}, {"gl", gl_png}})));
  const Side l{"left", &r.left}, rt{"right", &r.right}, g{"gl", &r.gl};
  std::vector<std::pair<std::string, Image8>> diff_panels;
  for (const auto& [x, y] : {std::pair{l, rt}, std::pair{l, g}, std::pair{rt, g}}) {
    HeatmapOptions h;
    h.name_a = x.run->renderer;
    h.name_b = y.run->renderer;
    std::string file = "depth_diff_" + x.role + "_" + y.role + ".png";
    Image8 image = depth_diff_image(x.run->frame, y.run->frame, h);
    set.add(out / file, png_bytes(image));
    diff_panels.push_back({x.run->renderer + " - " + y.run->renderer, std::move(image)});
    r.pairs.push_back({{"a", x.run->renderer},
                       {"b", y.run->renderer},
                       {"a_role", x.role},
                       {"b_role", y.role},
                       {"image", file},
                       {"diff", to_json(diff(x.run->frame, y.run->frame))}});
    // The referee judged the left-right pair (the mismatch classes are of that pair).
    if (x.role == "left" && y.role == "right") {
      r.pairs.back()["diff"]["referee"] = referee_json(r.classes);
      r.pairs.back()["diff"]["referee_by_kind"] = referee_by_kind_json(r.classes);
      r.pairs.back()["diff"]["depth_mismatch"] = r.classes.depth_mismatch;
    }
  }
  set.add(out / "side_by_side_diffs.png", png_bytes(side_by_side(diff_panels)));
}

// left_cost.png and right_cost.png: each side's work per pixel on one shared log scale, so a colour means the
// same count on both (a renderer that counts nothing per pixel, gl, gets no file).
void add_cost_images(const CompareArgs& a, const CompareResult& r, OutputSet& set) {
  const std::vector<uint32_t> left = total_cost(r.left.frame.cost), right = total_cost(r.right.frame.cost);
  uint32_t max = 0;
  for (const auto* v : {&left, &right})
    if (!v->empty()) max = std::max(max, *std::max_element(v->begin(), v->end()));
  const std::pair<const char*, const RenderRun*> sides[] = {{"left", &r.left}, {"right", &r.right}};
  for (const auto& [role, run] : sides) {
    const CostMap& cost = run->frame.cost;
    if (!cost.recorded()) continue;
    const std::vector<uint32_t>& total = role == std::string("left") ? left : right;
    const CostFigures f = cost_figures(total);
    const std::vector<std::string> title = {std::string(role) + ": " + run->renderer, total_cost_words(cost),
                                            "per pixel (log scale)",
                                            "mean " + std::to_string(int(std::lround(f.mean))) + ", max " +
                                                std::to_string(f.max)};
    set.add(std::filesystem::path(a.out) / (std::string(role) + "_cost.png"),
            png_bytes(cost_image(total, cost.width, cost.height, max, title)));
  }
}

// Stage 3: every image of the result into `set`.
void add_images(const CompareArgs& a, CompareResult& r, OutputSet& set) {
  const std::filesystem::path out(a.out);
  Image8 left_png = encode_srgb(r.left.frame), right_png = encode_srgb(r.right.frame);
  HeatmapOptions heat;
  heat.name_a = a.left;
  heat.name_b = a.right;
  Image8 heatmap = depth_diff_image(r.left.frame, r.right.frame, heat);
  set.add(out / "left.png", png_bytes(left_png));
  set.add(out / "right.png", png_bytes(right_png));
  set.add(out / "left_depth.pfm", depth_bytes("left_depth.pfm", depth_image(r.left.frame)));
  set.add(out / "right_depth.pfm", depth_bytes("right_depth.pfm", depth_image(r.right.frame)));
  set.add(out / "depth_diff.png", png_bytes(heatmap));
  set.add(out / "mismatch_classes.png", png_bytes(mismatch_overlay(r.classes, r.left.frame)));
  add_cost_images(a, r, set);
  if (a.three_way) {
    add_three_way_images(a, out, left_png, right_png, r, set);
  } else {
    set.add(out / "side_by_side.png", png_bytes(side_by_side({{"left: " + side_name(a, 0), left_png},
                                                              {"right: " + side_name(a, 1), right_png},
                                                              {"depth difference (left - right)", heatmap}})));
  }
}

nlohmann::json summary_json(const CompareArgs& a, const CompareResult& r) {
  const Scene& scene = r.scene;
  Features features = scene.features();
  nlohmann::json summary = {
      {"scene", a.scene.empty() ? std::string("default") : a.scene},
      {"width", scene.camera.width},
      {"height", scene.camera.height},
      {"triangles", scene.triangles.size()},
      {"spheres", scene.spheres.size()},
      {"degenerate_skipped", scene.degenerate_triangles},
      {"features", feature_names(features)},
      {"skipped", skipped_stages(features)},
      {"left", run_json(r.left, a.options[0], a.common.render)},
      {"right", run_json(r.right, a.options[1], a.common.render)},
      {"diff", to_json(r.report)},
      {"mismatch_classes", to_json(r.classes)},
      {"load_s", r.load_s},
      {"classify_s", r.classify_s},
      {"write_s", r.write_s},
      {"warnings", scene.warnings},
  };
  summary["diff"]["referee"] = referee_json(r.classes);
  summary["diff"]["referee_by_kind"] = referee_by_kind_json(r.classes);
  summary["diff"]["depth_mismatch"] = r.classes.depth_mismatch;
  if (a.three_way) {
    summary["gl"] = run_json(r.gl);
    summary["pairs"] = r.pairs;
  }
  return summary;
}

// Stage 3: the images and summary.json, as one set: the folder ends up with all of the new files or, after
// an error, a full disk or Ctrl-C, with all of the old ones (common/util/output_set.h).
nlohmann::json write_outputs(const CompareArgs& a, CompareResult& r) {
  const std::filesystem::path out(a.out);
  auto write_start = std::chrono::steady_clock::now();
  const std::vector<std::string> ours = compare_files(true);  // what a compare writes, or an earlier one wrote
  OutputSet set(r.scene.input_files, {out / ".rastray-compare.files", [ours](const std::string& name) {
                                        return std::find(ours.begin(), ours.end(), name) != ours.end();
                                      }});
  set.create_folder(out);
  add_images(a, r, set);
  r.write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();
  nlohmann::json summary = summary_json(a, r);
  set.add(out / "summary.json", summary.dump(2) + "\n");
  set.commit();
  return summary;
}

void print_run(const std::string& name, const RenderRun& run) {
  std::printf("  %-15s %8.3f s  %zu pixels covered\n", name.c_str(), run.time_s, run.frame.covered_count());
  std::printf("    %s\n", stages_words(run.frame.stages).c_str());
}

// The other two pairs of --three-way, a line each.
void print_pairs(const nlohmann::json& pairs) {
  for (size_t p = 1; p < pairs.size(); ++p) {
    const nlohmann::json& d = pairs[p]["diff"];
    const nlohmann::json& psnr = d["color"]["psnr"];
    std::printf(
        "  %s vs %s: coverage mismatch %llu, primitive mismatch %llu, depth rel mean %.3g max %.3g, "
        "colour max %.0f/255, PSNR %s dB\n",
        pairs[p]["a"].get<std::string>().c_str(), pairs[p]["b"].get<std::string>().c_str(),
        d["coverage_mismatch"].get<unsigned long long>(), d["prim_mismatch"].get<unsigned long long>(),
        d["depth_rel"]["mean"].get<double>(), d["depth_rel"]["max"].get<double>(), d["color"]["max"].get<double>(),
        psnr.is_number() ? std::to_string(psnr.get<double>()).c_str() : "inf");
  }
}

// Stage 4: the report on the console.
void print_report(const CompareArgs& a, const CompareResult& r, const std::string& scene_name) {
  const Scene& scene = r.scene;
  const DiffReport& report = r.report;
  std::printf("scene %s: %dx%d, %zu triangles, %zu spheres", scene_name.c_str(), scene.camera.width,
              scene.camera.height, scene.triangles.size(), scene.spheres.size());
  // Triangles dropped at load (zero area, often from float rounding far from the origin) are said too.
  if (scene.degenerate_triangles > 0)
    std::printf(" (%d of %zu dropped as zero-area)", scene.degenerate_triangles,
                scene.triangles.size() + size_t(scene.degenerate_triangles));
  std::printf("\n");
  print_run(side_name(a, 0), r.left);
  print_run(side_name(a, 1), r.right);
  if (a.three_way) print_run("gl", r.gl);
  std::printf(
      "  %scoverage mismatch %llu px, primitive mismatch %llu px, depth mismatch %llu px (same primitive, beyond "
      "both rounding bounds), eye depth |diff| mean %.3g max %.3g (scene units), relative mean %.3g\n",
      a.three_way ? (a.left + " vs " + a.right + ": ").c_str() : "", (unsigned long long)report.coverage_mismatch,
      (unsigned long long)report.prim_mismatch, (unsigned long long)r.classes.depth_mismatch, report.depth_abs.mean,
      report.depth_abs.max, report.depth_rel.mean);
  std::printf("  colour max %.0f/255, PSNR %s dB\n", report.color.max,
              std::isinf(report.color.psnr) ? "inf" : std::to_string(report.color.psnr).c_str());
  print_pairs(r.pairs);
  // Each class in words with its summary.json name: "exact edge tie (fill_rule_edge) 12".
  std::printf("  mismatch classes:");
  const char* sep = " ";
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c)
    if (r.classes.count[c]) {
      std::printf("%s%s %llu", sep, mismatch_title_and_name(MismatchClass(c)).c_str(),
                  (unsigned long long)r.classes.count[c]);
      sep = ", ";
    }
  // Who is right where they differ: the exact first hit of the pixel's ray, the exact shadow rays.
  std::printf("\n  referee (exact, %.3f s with the classes):", r.classify_s);
  for (size_t v = 1; v < size_t(Verdict::Count); ++v)
    std::printf(" %s %llu", kVerdictNames[v], (unsigned long long)r.classes.verdicts[v]);
  // The same by kind of disagreement ("depth: left_right 12"), the kinds with judged pixels only.
  for (size_t k = 1; k < size_t(Disagreement::Count); ++k) {
    const auto& by = r.classes.by_kind[k];
    if (std::accumulate(by.begin() + 1, by.end(), uint64_t(0)) == 0) continue;
    std::printf("\n    %s:", kDisagreementNames[k]);
    for (size_t v = 1; v < size_t(Verdict::Count); ++v)
      if (by[v]) std::printf(" %s %llu", kVerdictNames[v], (unsigned long long)by[v]);
  }
  // What the scene has, and the stages left out because it has nothing for them (a mesh torus is triangles).
  std::printf("\n  the scene has: %s\n", scene_has_words(scene).c_str());
  std::printf("  left out: %s\n", left_out_words(scene).c_str());
  if (a.three_way)
    std::printf(
        "wrote %s/{left,right,gl}.png, {left,right,gl}_depth.pfm, {left,right}_cost.png, depth_diff.png, "
        "depth_diff_{left_right,left_gl,right_gl}.png, mismatch_classes.png, side_by_side.png, side_by_side_diffs.png, "
        "summary.json\n",
        a.out.c_str());
  else
    std::printf(
        "wrote %s/{left,right}.png, {left,right}_depth.pfm, {left,right}_cost.png, depth_diff.png, "
        "mismatch_classes.png, side_by_side.png, summary.json\n",
        a.out.c_str());
}

int run_compare(CompareArgs& a) {
  resolve_common_options(a.common);
  a.common.render.cost_map = true;  // left_cost.png, right_cost.png and summary.json's "cost"
  a.options = side_options(a.common.render, a.sides);

  renderer_named(a.left);  // an unknown name is refused before the scene is read
  renderer_named(a.right);
  check_three_way(a);
  CompareResult r;
  r.scene = load_scene_for(a.scene, a.common.size, r.load_s, a.common.render.memory);
  refuse_folder_onto_input("--out", a.out, compare_files(a.three_way), r.scene.input_files);
  check_output_dir(a.out);
  render_and_compare(a, r);
  nlohmann::json summary = write_outputs(a, r);
  if (a.json)
    print_json(summary);
  else
    print_report(a, r, summary["scene"].get<std::string>());
  return 0;
}
}  // namespace

Command add_compare(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand("compare", "render a scene with two loops and diff them");
  sub->add_option("scene", args->scene, "scene .json or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb; default: the built-in scene)");
  sub->add_option("--left", args->left, "left renderer: raster, raster-naive, raytrace, raytrace-naive, gl");
  sub->add_option("--right", args->right, "right renderer");
  sub->add_option("--out", args->out, "output folder (default: out)");
  sub->add_flag("--json", args->json, "print summary.json on stdout");
  sub->add_flag(
      "--three-way", args->three_way,
      "also render with gl (OSMesa) and diff all three pairs: gl.png, depth_diff_{left_right,left_gl,right_gl}.png, "
      "summary.json \"pairs\"");
  add_common_options(*sub, args->common);
  add_side_options(*sub, args->sides);
  return [sub, args] { return sub->parsed() ? run_compare(*args) : -1; };
}

}  // namespace rastray::cli
