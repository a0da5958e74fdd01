// rastray compare: two renderers on one scene, their images, depths, the diff and a summary;
// with --three-way the GL reference as a third, and the diffs of all three pairs.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/output_dir.h"
#include "common/image/compose.h"
#include "compare/diff.h"
#include "common/util/errors.h"
#include "common/image/heatmap.h"
#include "common/image/image_io.h"
#include "compare/mismatch.h"
#include "common/util/output_set.h"

namespace rastray::cli {

namespace {
struct CompareArgs {
  std::string scene, left = "raster", right = "raytrace", out = "out";
  bool json = false;
  bool three_way = false;  // also the GL reference, and the three pairwise diffs
  CommonOptions common;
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
  std::vector<std::string> files = {"left.png", "right.png", "left_depth.pfm", "right_depth.pfm", "depth_diff.png",
                                    "mismatch_classes.png", "side_by_side.png", "summary.json"};
  if (three_way)
    files.insert(files.end(), {"gl.png", "gl_depth.pfm", "depth_diff_left_right.png", "depth_diff_left_gl.png",
                               "depth_diff_right_gl.png", "side_by_side_diffs.png"});
  return files;
}

int run_compare(CompareArgs& a) {
  resolve_common_options(a.common);
  if (!is_renderer(a.left)) render_with(a.left, Scene{}, a.common.render);  // throws the clear error
  if (!is_renderer(a.right)) render_with(a.right, Scene{}, a.common.render);
  check_three_way(a);
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.common.size, load_s);
  refuse_folder_onto_input("--out", a.out, compare_files(a.three_way), scene.input_files);
  check_output_dir(a.out);
  const std::filesystem::path out(a.out);

  progress("rendering left: " + a.left);
  RenderRun left = render_with(a.left, scene, a.common.render);
  progress("rendering right: " + a.right);
  RenderRun right = render_with(a.right, scene, a.common.render);
  RenderRun gl;
  if (a.three_way) {
    progress("rendering third: gl");
    gl = render_with("gl", scene, a.common.render);
  }
  DiffReport report = diff(left.frame, right.frame);
  MismatchReport classes = classify_mismatches(scene, left.frame, right.frame);

  // Every file of the result goes into one set: the folder ends up with all of the new ones or, after an
  // error, a full disk or Ctrl-C, with all of the old ones (common/util/output_set.h).
  auto write_start = std::chrono::steady_clock::now();
  OutputSet set(out / ".rastray-compare.files");
  set.create_folder(out);
  Image8 left_png = encode_srgb(left.frame), right_png = encode_srgb(right.frame);
  HeatmapOptions heat;
  heat.name_a = a.left;
  heat.name_b = a.right;
  Image8 heatmap = depth_diff_image(left.frame, right.frame, heat);
  set.add(out / "left.png", png_bytes(left_png));
  set.add(out / "right.png", png_bytes(right_png));
  set.add(out / "left_depth.pfm", depth_bytes("left_depth.pfm", depth_image(left.frame)));
  set.add(out / "right_depth.pfm", depth_bytes("right_depth.pfm", depth_image(right.frame)));
  set.add(out / "depth_diff.png", png_bytes(heatmap));
  set.add(out / "mismatch_classes.png", png_bytes(mismatch_overlay(classes, left.frame)));
  nlohmann::json pairs = nlohmann::json::array();
  if (a.three_way) {
    // The three renderers side by side, and each pair's diff: a - b as the heatmap's sign.
    Image8 gl_png = encode_srgb(gl.frame);
    set.add(out / "gl.png", png_bytes(gl_png));
    set.add(out / "gl_depth.pfm", depth_bytes("gl_depth.pfm", depth_image(gl.frame)));
    set.add(out / "side_by_side.png",
            png_bytes(side_by_side({{"left: " + a.left, left_png}, {"right: " + a.right, right_png}, {"gl", gl_png}})));
    const Side l{"left", &left}, r{"right", &right}, g{"gl", &gl};
    std::vector<std::pair<std::string, Image8>> diff_panels;
    for (const auto& [x, y] : {std::pair{l, r}, std::pair{l, g}, std::pair{r, g}}) {
      HeatmapOptions h;
      h.name_a = x.run->renderer;
      h.name_b = y.run->renderer;
      std::string file = "depth_diff_" + x.role + "_" + y.role + ".png";
      Image8 image = depth_diff_image(x.run->frame, y.run->frame, h);
      set.add(out / file, png_bytes(image));
      diff_panels.push_back({x.run->renderer + " - " + y.run->renderer, std::move(image)});
      pairs.push_back({{"a", x.run->renderer}, {"b", y.run->renderer}, {"a_role", x.role}, {"b_role", y.role},
                       {"image", file}, {"diff", to_json(diff(x.run->frame, y.run->frame))}});
    }
    set.add(out / "side_by_side_diffs.png", png_bytes(side_by_side(diff_panels)));
  } else {
    set.add(out / "side_by_side.png", png_bytes(side_by_side({{"left: " + a.left, left_png},
                                                              {"right: " + a.right, right_png},
                                                              {"depth difference (left - right)", heatmap}})));
  }
  double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();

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
      {"left", run_json(left)},
      {"right", run_json(right)},
      {"diff", to_json(report)},
      {"mismatch_classes", to_json(classes)},
      {"load_s", load_s},
      {"write_s", write_s},
      {"warnings", scene.warnings},
  };
  if (a.three_way) {
    summary["gl"] = run_json(gl);
    summary["pairs"] = pairs;
  }
  std::string text = summary.dump(2) + "\n";
  set.add(out / "summary.json", text);
  set.commit();

  if (a.json) {
    print_json(summary);
  } else {
    std::printf("scene %s: %dx%d, %zu triangles, %zu spheres", summary["scene"].get<std::string>().c_str(),
                scene.camera.width, scene.camera.height, scene.triangles.size(), scene.spheres.size());
    // Triangles dropped at load (zero area, often from float rounding far from the origin) are said too.
    if (scene.degenerate_triangles > 0)
      std::printf(" (%d of %zu dropped as zero-area)", scene.degenerate_triangles,
                  scene.triangles.size() + size_t(scene.degenerate_triangles));
    std::printf("\n");
    std::printf("  %-15s %8.3f s  %zu pixels covered\n", a.left.c_str(), left.time_s, left.frame.covered_count());
    std::printf("  %-15s %8.3f s  %zu pixels covered\n", a.right.c_str(), right.time_s, right.frame.covered_count());
    if (a.three_way) std::printf("  %-15s %8.3f s  %zu pixels covered\n", "gl", gl.time_s, gl.frame.covered_count());
    std::printf("  %scoverage mismatch %llu, primitive mismatch %llu, depth |diff| mean %.3g max %.3g, rel mean %.3g\n",
                a.three_way ? (a.left + " vs " + a.right + ": ").c_str() : "",
                (unsigned long long)report.coverage_mismatch, (unsigned long long)report.prim_mismatch,
                report.depth_abs.mean, report.depth_abs.max, report.depth_rel.mean);
    std::printf("  colour max %.0f/255, PSNR %s dB\n", report.color.max,
                std::isinf(report.color.psnr) ? "inf" : std::to_string(report.color.psnr).c_str());
    for (size_t p = 1; p < pairs.size(); ++p) {
      const nlohmann::json& d = pairs[p]["diff"];
      const nlohmann::json& psnr = d["color"]["psnr"];
      std::printf("  %s vs %s: coverage mismatch %llu, primitive mismatch %llu, depth rel mean %.3g max %.3g, "
                  "colour max %.0f/255, PSNR %s dB\n",
                  pairs[p]["a"].get<std::string>().c_str(), pairs[p]["b"].get<std::string>().c_str(),
                  d["coverage_mismatch"].get<unsigned long long>(), d["prim_mismatch"].get<unsigned long long>(),
                  d["depth_rel"]["mean"].get<double>(), d["depth_rel"]["max"].get<double>(), d["color"]["max"].get<double>(),
                  psnr.is_number() ? std::to_string(psnr.get<double>()).c_str() : "inf");
    }
    std::printf("  mismatch classes:");
    for (size_t c = 1; c < size_t(MismatchClass::Count); ++c)
      if (classes.count[c]) std::printf(" %s %llu", kMismatchNames[c], (unsigned long long)classes.count[c]);
    std::printf("\n  skipped: ");
    auto skipped = skipped_stages(features);
    for (size_t i = 0; i < skipped.size(); ++i) std::printf("%s%s", i ? "; " : "", skipped[i].c_str());
    std::printf("%s\n", skipped.empty() ? "nothing" : "");
    if (a.three_way)
      std::printf("wrote %s/{left,right,gl}.png, {left,right,gl}_depth.pfm, depth_diff.png, "
                  "depth_diff_{left_right,left_gl,right_gl}.png, mismatch_classes.png, side_by_side.png, side_by_side_diffs.png, summary.json\n",
                  a.out.c_str());
    else
      std::printf("wrote %s/{left,right}.png, {left,right}_depth.pfm, depth_diff.png, mismatch_classes.png, "
                  "side_by_side.png, summary.json\n",
                  a.out.c_str());
  }
  return 0;
}
}  // namespace

Command add_compare(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand("compare", "render a scene with two loops and diff them");
  sub->add_option("scene", args->scene, "scene .json or bare .obj (default: the built-in scene)");
  sub->add_option("--left", args->left, "left renderer: raster, raster-naive, raytrace, raytrace-naive, gl");
  sub->add_option("--right", args->right, "right renderer");
  sub->add_option("--out", args->out, "output folder (default: out)");
  sub->add_flag("--json", args->json, "print summary.json on stdout");
  sub->add_flag("--three-way", args->three_way,
                "also render with gl (OSMesa) and diff all three pairs: gl.png, depth_diff_{left_right,left_gl,right_gl}.png, "
                "summary.json \"pairs\"");
  add_common_options(*sub, args->common);
  return [sub, args] { return sub->parsed() ? run_compare(*args) : -1; };
}

}  // namespace rastray::cli
