// rastray diff: an image-diff assertion for anyone's tests. Exit 0 within tolerance, 1 outside, 2 bad input.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/option_checks.h"
#include "common/image/heatmap.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "compare/diff.h"

namespace rastray::cli {

namespace {
struct DiffArgs {
  std::string a, b, depth_a, depth_b, out;
  double tolerance = 0;
  int threads = 0;  // accepted and checked like every command's; the diff itself is one pass on one thread
  std::optional<double> depth_tolerance;  // not checked unless given
  bool json = false;
};

int run_diff(DiffArgs& d) {
  if (d.depth_a.empty() != d.depth_b.empty()) throw InputError("--depth-a and --depth-b go together");
  const std::vector<std::string> inputs = {d.a, d.b, d.depth_a, d.depth_b};
  refuse_output_onto_input("--out", d.out, inputs);
  Image8 a = drop_alpha(read_png(d.a)), b = drop_alpha(read_png(d.b));
  if (a.width != b.width || a.height != b.height)
    throw InputError(d.b + ": is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", " + d.a + " is " +
                     std::to_string(a.width) + "x" + std::to_string(a.height));
  DepthImage da, db;
  bool depths = !d.depth_a.empty();
  if (depths) {
    da = read_depth(d.depth_a);
    db = read_depth(d.depth_b);
    if (da.width != a.width || da.height != a.height)
      throw InputError(d.depth_a + ": is " + std::to_string(da.width) + "x" + std::to_string(da.height) +
                       ", the images are " + std::to_string(a.width) + "x" + std::to_string(a.height));
    if (db.width != a.width || db.height != a.height)
      throw InputError(d.depth_b + ": is " + std::to_string(db.width) + "x" + std::to_string(db.height) +
                       ", the images are " + std::to_string(a.width) + "x" + std::to_string(a.height));
  }
  DiffReport report = depths ? diff(a, b, &da, &db) : diff(a, b);
  if (!d.out.empty()) {
    OutputSet set(inputs);
    if (depths) {
      set.add(d.out, png_bytes(depth_diff_image(da, db)));
    } else {
      // Without depth: the per-pixel colour difference, amplified x4, as grey.
      Image8 heat(a.width, a.height);
      for (size_t i = 0; i < heat.rgb.size(); i += 3) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
        heat.rgb[i] = heat.rgb[i + 1] = heat.rgb[i + 2] = uint8_t(std::min(255, m * 4));
      }
      set.add(d.out, png_bytes(heat));
    }
    set.commit();
  }
  // Pass: colour within tolerance, no coverage mismatch, and depth within its tolerance when given.
  bool pass = report.color.max <= d.tolerance && report.coverage_mismatch == 0;
  if (depths && d.depth_tolerance) pass = pass && report.depth_abs.max <= *d.depth_tolerance;
  nlohmann::json j = to_json(report);
  j["pass"] = pass;
  j["tolerance"] = d.tolerance;
  if (d.json) {
    print_json(j);
  } else {
    std::printf("%s: colour max %.0f (tolerance %g), PSNR %s dB", pass ? "same within tolerance" : "DIFFERENT",
                report.color.max, d.tolerance,
                std::isinf(report.color.psnr) ? "inf" : std::to_string(report.color.psnr).c_str());
    if (depths)
      std::printf(", coverage mismatch %llu, depth max %.3g", (unsigned long long)report.coverage_mismatch,
                  report.depth_abs.max);
    std::printf("\n");
  }
  return pass ? 0 : 1;
}
}  // namespace

Command add_diff(CLI::App& app) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* sub = app.add_subcommand("diff", "compare two PNGs (and depths): exit 0 same, 1 different, 2 bad input");
  sub->add_option("a", args->a, "first PNG")->required();
  sub->add_option("b", args->b, "second PNG")->required();
  sub->add_option("--depth-a", args->depth_a, "depth of the first (.pfm or .exr)");
  sub->add_option("--depth-b", args->depth_b, "depth of the second");
  sub->add_option("--tolerance", args->tolerance, "largest allowed colour difference per channel, 0-255 (default 0)")
      ->check(number_in(0, 255));
  sub->add_option("--depth-tolerance", args->depth_tolerance,
                  "largest allowed absolute depth difference (default: not checked)")
      ->check(number_at_least(0));
  sub->add_option("--out", args->out, "write a difference image (PNG)");
  sub->add_flag("--json", args->json, "print the report as JSON");
  sub->add_option("--threads", args->threads, "worker threads, 0 to 256 (taken by every command; diff uses one)")
      ->check(integer_in(0, kMaxThreads));
  return [sub, args] { return sub->parsed() ? run_diff(*args) : -1; };
}

}  // namespace rastray::cli
