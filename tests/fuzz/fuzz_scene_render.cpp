// Scenes at the edges of the number line, rendered: the fuzz bytes choose a camera (eye, target, up, fovy from
// 1e-12 to 179.99 degrees, near and far), a few triangles, spheres, tori, cylinders, capsules and lights with
// magnitudes from 1e-30 to 3e38, and the variants (the root finder and bound among them); the scene is written as JSON and loaded by parse_scene_json, the path `rastray
// render scene.json` takes, so an InputError is the exit-2 case. A 32x24 frame on one thread is then drawn by
// each renderer (all four, or only $RASTRAY_FUZZ_RENDERER), and the fast rasterizer's cursor is stepped as
// `rastray step` does. A crash, a sanitizer report, a hang or a broken invariant is a finding.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/scene/load/scene_loader.h"
#include "common/shading/drawn_triangles.h"
#include "common/util/errors.h"
#include "fuzz_support.h"
#include "renderers/loop_cursors.h"
#include "renderers/renderers.h"

namespace {
using rastray::fuzz::invariant_failed;

// A number of any magnitude from 1e-30 to 3.4e38 (either sign), or a small integer (ordinary geometry).
double any_number(FuzzedDataProvider& in) {
  const uint8_t kind = in.ConsumeIntegral<uint8_t>();
  if (kind < 96) return double(int(kind % 21) - 10);  // -10 .. 10
  const double mantissa = in.ConsumeFloatingPointInRange(1.0, 3.4);
  const double value = mantissa * std::pow(10.0, double(in.ConsumeIntegralInRange(-30, 38)));
  return kind & 1 ? -value : value;
}

nlohmann::json point(FuzzedDataProvider& in) { return {any_number(in), any_number(in), any_number(in)}; }

double positive(FuzzedDataProvider& in) {
  const double v = std::fabs(any_number(in));
  return v > 0 ? v : 1.0;
}

// fovy: tiny (1e-12 up), ordinary, or up to 179.99 degrees.
double fovy(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0:
      return std::pow(10.0, in.ConsumeFloatingPointInRange(-12.0, 0.0));
    case 1:
      return 179.99;
    case 2:
      return in.ConsumeFloatingPointInRange(1e-3, 179.99);
    default:
      return 45.0;
  }
}

nlohmann::json scene_json(FuzzedDataProvider& in) {
  nlohmann::json s;
  s["camera"] = {{"eye", point(in)}, {"target", point(in)}, {"fovy", fovy(in)}, {"width", 32}, {"height", 24}};
  if (in.ConsumeBool()) s["camera"]["up"] = point(in);
  const double near_plane = positive(in);
  s["camera"]["near"] = near_plane;
  s["camera"]["far"] = in.ConsumeBool() ? near_plane * 1e4 : positive(in);
  nlohmann::json positions = nlohmann::json::array(), triangles = nlohmann::json::array();
  const int triangle_count = in.ConsumeIntegralInRange(0, 4);
  for (int t = 0; t < triangle_count; ++t) {
    for (int k = 0; k < 3; ++k) positions.push_back(point(in));
    triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  if (triangle_count > 0) s["meshes"] = {{{"positions", positions}, {"triangles", triangles}}};
  const int sphere_count = in.ConsumeIntegralInRange(triangle_count > 0 ? 0 : 1, 2);
  for (int i = 0; i < sphere_count; ++i) s["spheres"].push_back({{"center", point(in)}, {"radius", positive(in)}});
  // At most one torus, cylinder and capsule, every field from the bytes (a spindle torus, a radius of 1e-30).
  if (in.ConsumeBool())
    s["tori"].push_back({{"center", point(in)}, {"axis", point(in)}, {"major_radius", positive(in)},
                         {"minor_radius", positive(in)}});
  if (in.ConsumeBool())
    s["cylinders"].push_back({{"a", point(in)}, {"b", point(in)}, {"radius", positive(in)}, {"caps", in.ConsumeBool()}});
  if (in.ConsumeBool()) s["capsules"].push_back({{"a", point(in)}, {"b", point(in)}, {"radius", positive(in)}});
  const int light_count = in.ConsumeIntegralInRange(0, 2);
  for (int i = 0; i < light_count; ++i) s["lights"].push_back({{"position", point(in)}});
  return s;
}

rastray::RenderOptions options(FuzzedDataProvider& in) {
  using namespace rastray;
  RenderOptions o;
  o.threads = 1;
  // Small shadow maps and coarse spheres keep an execution in milliseconds (the automatic tessellation reaches
  // 512 segments, half a million triangles a sphere: seconds under the sanitizers, which libFuzzer takes for a
  // hang). The automatic level itself is computed for every sphere in LLVMFuzzerTestOneInput.
  o.shadow_map_size = 16;
  o.sphere_segments = in.ConsumeIntegralInRange(3, 24);
  o.tessellation = in.ConsumeIntegralInRange(3, 24);
  o.roots.method = geometry::RootFinder(in.ConsumeIntegralInRange(0, 4));
  o.roots.bound = geometry::RootBound(in.ConsumeIntegralInRange(0, 2));
  o.roots.max_steps = in.ConsumeIntegralInRange(1, 64);
  o.edge_functions = EdgeFunctions(in.ConsumeIntegralInRange(0, 3));
  o.depth_format = DepthFormat(in.ConsumeIntegralInRange(0, 3));
  o.top_left_rule = in.ConsumeBool();
  o.perspective_correct = in.ConsumeBool();
  o.ray_triangle = RayTriangleMethod(in.ConsumeIntegralInRange(0, 2));
  o.precision = in.ConsumeBool() ? Precision::Double : Precision::Float;
  return o;
}

// What every finished frame must be: the camera's size, and each pixel either covered, at a finite positive
// depth, or empty at +inf (a covered pixel at +inf is what a far vertex once gave: issue 14, item 7).
void check_frame(const rastray::FrameBuffer& f, const std::string& renderer) {
  if (f.width != 32 || f.height != 24) invariant_failed(renderer + ": frame size");
  for (size_t i = 0; i < f.prim.size(); ++i) {
    const bool covered = f.prim[i] != rastray::kNoPrim;
    if (covered && !(std::isfinite(f.depth[i]) && f.depth[i] > 0))
      invariant_failed(renderer + ": covered, depth not finite");
    if (!covered && f.depth[i] != rastray::kNoDepth) invariant_failed(renderer + ": empty pixel with a depth");
  }
}

// `rastray step --renderer raster`: pixel steps, then triangle steps, then the end, with counts in range.
void step_fast_cursor(const rastray::Scene& scene, const rastray::RenderOptions& o) {
  using namespace rastray;
  std::unique_ptr<LoopCursor> cursor = make_loop_cursor("raster", scene, o);
  const uint64_t pixels = uint64_t(scene.camera.width) * uint64_t(scene.camera.height);
  for (int i = 0; i < 64 && cursor->advance(StepUnit::Inner); ++i) {
    const CursorPosition p = cursor->position();
    if (p.inner_total > 2 * pixels || p.inner > p.inner_total)
      invariant_failed("raster cursor: pixel counts out of range");
  }
  cursor->advance(StepUnit::Outer, 8);
  cursor->advance(StepUnit::End);
  check_frame(cursor->frame(), "raster cursor");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  FuzzedDataProvider in(data, size);
  const std::string text = scene_json(in).dump();
  const RenderOptions o = options(in);
  Scene scene;
  try {
    scene = parse_scene_json(text, fuzz::scratch_dir(), "fuzz.json");
  } catch (const InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos)
      invariant_failed(std::string("multi-line error: ") + e.what());
    return 0;  // exit status 2: refused at load
  }
  // The rasterizer's automatic sphere tessellation, from the sphere's size on screen (inf through a tiny fovy).
  RenderOptions automatic = o;
  automatic.sphere_segments = 0;
  automatic.tessellation = 0;
  for (const Sphere& s : scene.spheres) {
    const int n = sphere_segments(s, CameraFrame(scene.camera), automatic);
    if (n < 16 || n > 512) invariant_failed("automatic sphere tessellation out of range");
  }
  for (const AnalyticShape& s : scene.analytic) {
    const int n = analytic_segments(s, CameraFrame(scene.camera), automatic);
    if (n < 16 || n > 512) invariant_failed("automatic shape tessellation out of range");
  }
  const char* only = std::getenv("RASTRAY_FUZZ_RENDERER");
  for (const char* renderer : {"raster", "raster-naive", "raytrace", "raytrace-naive"}) {
    if (only && *only && std::string(only) != renderer) continue;
    try {
      check_frame(render_with(renderer, scene, o).frame, renderer);
    } catch (const InputError& e) {
      invariant_failed(std::string(renderer) + ": a loaded scene refused while rendering: " + e.what());
    }
  }
  if (!only || !*only || std::string(only) == "raster") step_fast_cursor(scene, o);
  return 0;
}
