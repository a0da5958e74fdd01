// The renderer registry: one table of every renderer this build has -- its name, loop order, what one
// step of its loops is, and how to render, step, probe and preview it. The CLI and the viewer choose and
// describe renderers only through this table; adding a renderer is one entry (and its own folder).
#pragma once
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/loop_cursor.h"
#include "common/step/pixel_probe.h"
#include "common/step/progressive_rows.h"
#include "compare/side.h"

namespace rastray {

enum class RendererId : uint8_t { Raster, RasterNaive, Raytrace, RaytraceNaive, Gl };
// The lecture's two loop orders, and a loop we cannot see into (it runs inside Mesa).
enum class LoopOrder : uint8_t { TriangleThenPixel, PixelThenTriangle, InsideMesa };

struct RenderRun;

struct RendererEntry {
  RendererId id;
  std::string_view name;  // what --renderer, --left and --right accept
  LoopOrder order;
  bool naive;  // the lecture's loop as written: no bounding box, no acceleration structure
  SideKind side;  // how it decides visibility, as compare's classes need it (renderers/side_description.h)
  std::string_view description;  // one line under a panel
  std::string_view outer_unit;  // what one step of the outer loop visits ("triangles", "pixels")
  std::string_view inner_unit;  // ... and of the inner loop
  std::string_view honours;  // the RenderOptions variants it honours
  void (*render)(const Scene&, const RenderOptions&, RenderRun&);  // fills frame and notes
  // nullptr: the loop cannot be stepped (it runs in one call inside Mesa). `scene` must outlive the cursor.
  std::unique_ptr<LoopCursor> (*make_cursor)(const Scene& scene, const RenderOptions& options);
  // nullptr: the probe can only read the frame's values.
  std::unique_ptr<PixelExplainer> (*make_explainer)(std::shared_ptr<const Scene> scene, const RenderOptions& options);
  // nullptr: the frame is drawn whole (a progressive panel shows it when it is done).
  std::unique_ptr<ProgressiveRows> (*make_rows)(const Scene& scene, const RenderOptions& options);
};

// Every renderer this build has, in the order help texts list them.
std::span<const RendererEntry> renderer_table();
// The entry of `name`, or nullptr for a name this build does not have.
const RendererEntry* find_renderer(std::string_view name);
// The entry of `name`; throws InputError naming the choices ("gl" without OSMesa says how to get it).
const RendererEntry& renderer_named(std::string_view name);
const RendererEntry& renderer_entry(RendererId id);  // throws InputError when this build lacks it

}  // namespace rastray
