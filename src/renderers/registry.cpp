#include "renderers/registry.h"

#include "common/util/errors.h"
#include "raster/raster.h"
#include "raster/raster_cursors.h"
#include "rastray/build_features.h"
#include "raytrace/raytrace.h"
#include "raytrace/raytrace_cursors.h"
#include "renderers/renderers.h"
#ifdef RASTRAY_HAVE_GLREF
#include "glref/glref.h"
#endif

namespace rastray {

namespace {

// A renderer whose whole output is its frame.
template <FrameBuffer (*Render)(const Scene&, const RenderOptions&)>
void frame_only(const Scene& scene, const RenderOptions& options, RenderRun& run) {
  run.frame = Render(scene, options);
}

#ifdef RASTRAY_HAVE_GLREF
void render_gl(const Scene& scene, const RenderOptions& options, RenderRun& run) {
  glref::GlFrame gl = glref::render(scene, options);
  run.frame = std::move(gl.frame);
  run.notes = std::move(gl.notes);
}
#endif

constexpr std::string_view kRasterOptions = "sphere segments, shadow bias, shadow map size, texture filter";
constexpr std::string_view kRayOptions = "ray-triangle method, precision, shadow epsilon, texture filter";

const RendererEntry kEntries[] = {
    {RendererId::Raster, "raster", LoopOrder::TriangleThenPixel, false, SideKind::Rasterizer,
     "triangle → pixel: edge functions, z-buffer", "triangles", "pixels of its box",
     "edge functions, top-left rule, affine, depth format, sphere segments, shadow bias, shadow map size, "
     "texture filter",
     frame_only<raster::render_fast>, raster::make_fast_cursor, raster::make_edge_explainer, nullptr},
    {RendererId::RasterNaive, "raster-naive", LoopOrder::TriangleThenPixel, true, SideKind::RayCaster,
     "triangle → pixel: every pixel's ray test", "primitives", "pixels", kRayOptions, frame_only<raster::render_naive>,
     raster::make_naive_cursor, raytrace::make_naive_explainer, raster::make_naive_rows},
    {RendererId::Raytrace, "raytrace", LoopOrder::PixelThenTriangle, false, SideKind::RayCaster,
     "pixel → triangle: BVH, closest hit", "pixels", "BVH nodes and primitives", kRayOptions,
     frame_only<raytrace::render_fast>, raytrace::make_fast_cursor, raytrace::make_fast_explainer, nullptr},
    {RendererId::RaytraceNaive, "raytrace-naive", LoopOrder::PixelThenTriangle, true, SideKind::RayCaster,
     "pixel → triangle: every primitive", "pixels", "primitives", kRayOptions, frame_only<raytrace::render_naive>,
     raytrace::make_naive_cursor, raytrace::make_naive_explainer, raytrace::make_naive_rows},
#ifdef RASTRAY_HAVE_GLREF
    {RendererId::Gl, "gl", LoopOrder::InsideMesa, false, SideKind::Gl, "OpenGL reference: Mesa llvmpipe (OSMesa)", "",
     "", kRasterOptions, render_gl, nullptr, nullptr, nullptr},
#endif
};

std::string names_list() {
  std::string list;
  for (const RendererEntry& e : renderer_table()) list += (list.empty() ? "" : ", ") + std::string(e.name);
  return list;
}

}  // namespace

std::span<const RendererEntry> renderer_table() { return kEntries; }

const RendererEntry* find_renderer(std::string_view name) {
  for (const RendererEntry& e : renderer_table())
    if (e.name == name) return &e;
  return nullptr;
}

const RendererEntry& renderer_named(std::string_view name) {
  if (const RendererEntry* e = find_renderer(name)) return *e;
  if (name == "gl") throw InputError("renderer 'gl': this build has no OSMesa (install libosmesa6-dev and rebuild)");
  throw InputError("unknown renderer '" + std::string(name) + "': expected one of " + names_list());
}

const RendererEntry& renderer_entry(RendererId id) {
  for (const RendererEntry& e : renderer_table())
    if (e.id == id) return e;
  throw InputError("renderer 'gl': this build has no OSMesa (install libosmesa6-dev and rebuild)");
}

}  // namespace rastray
