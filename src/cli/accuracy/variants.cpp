#include "cli/accuracy/variants.h"

namespace rastray::cli {

std::vector<Variant> accuracy_variants(const RenderOptions& base, bool naive) {
  std::vector<Variant> v;
  auto add = [&](std::string label, std::string renderer, auto change) {
    RenderOptions o = base;
    change(o);
    v.push_back({std::move(label), std::move(renderer), o});
  };
  auto same = [](RenderOptions&) {};
  // Ray-triangle method x precision, in the raycaster.
  const std::pair<RayTriangleMethod, const char*> methods[] = {{RayTriangleMethod::Watertight, "watertight"},
                                                               {RayTriangleMethod::MollerTrumbore, "moller"},
                                                               {RayTriangleMethod::Planar, "planar"}};
  for (const auto& [m, name] : methods) {
    for (Precision p : {Precision::Double, Precision::Float}) {
      add(std::string("rt ") + name + (p == Precision::Float ? " f32" : " f64"), "raytrace",
          [m = m, p](RenderOptions& o) {
            o.ray_triangle = m;
            o.precision = p;
          });
    }
  }
  // The shadow rays' classic tolerance instead of the error-bound offset: scaled (main's former default), fixed.
  add("rt eps scaled", "raytrace", [](RenderOptions& o) { o.shadow_offset = ShadowOffset::Epsilon; });
  add("rt eps fixed", "raytrace", [](RenderOptions& o) {
    o.shadow_offset = ShadowOffset::Epsilon;
    o.shadow_epsilon_scaled = false;
  });
  add("rt nearest tex", "raytrace", [](RenderOptions& o) { o.texture_filter = TextureFilter::Nearest; });
  // The rasterizer: its defaults, tessellation levels, texture filter, shadow-map resolution.
  add("raster", "raster", same);
  for (int seg : {8, 16, 32, 128})
    add("raster sphere " + std::to_string(seg), "raster", [seg](RenderOptions& o) { o.sphere_segments = seg; });
  add("raster nearest tex", "raster", [](RenderOptions& o) { o.texture_filter = TextureFilter::Nearest; });
  add("raster smap 256", "raster", [](RenderOptions& o) { o.shadow_map_size = 256; });
  add("raster smap 2048", "raster", [](RenderOptions& o) { o.shadow_map_size = 2048; });
  // The rasterizer's pixel loop: edge arithmetic, tie rule, interpolation, depth buffer format.
  const std::pair<EdgeFunctions, const char*> edges[] = {{EdgeFunctions::Float, "raster float edges"},
                                                         {EdgeFunctions::Fixed4, "raster fixed4"},
                                                         {EdgeFunctions::Fixed8, "raster fixed8"}};
  for (const auto& [e, name] : edges) add(name, "raster", [e = e](RenderOptions& o) { o.edge_functions = e; });
  add("raster top-left off", "raster", [](RenderOptions& o) { o.top_left_rule = false; });
  add("raster affine", "raster", [](RenderOptions& o) { o.perspective_correct = false; });
  const std::pair<DepthFormat, const char*> depths[] = {{DepthFormat::Float, "raster z float"},
                                                        {DepthFormat::ReversedFloat, "raster z reversed"},
                                                        {DepthFormat::Int24, "raster z 24-bit"}};
  for (const auto& [d, name] : depths) add(name, "raster", [d = d](RenderOptions& o) { o.depth_format = d; });
  // Samples per pixel: colour error falls, time grows.
  for (int spp : {4, 16}) {
    add("raster " + std::to_string(spp) + "spp", "raster", [spp](RenderOptions& o) { o.samples_per_pixel = spp; });
    add("rt " + std::to_string(spp) + "spp", "raytrace", [spp](RenderOptions& o) { o.samples_per_pixel = spp; });
  }
  if (naive) {
    add("raster-naive", "raster-naive", same);
    add("raytrace-naive", "raytrace-naive", same);
  }
  return v;
}

}  // namespace rastray::cli
