// The compare tab's structure overlay: over a raytrace panel its acceleration structure projected by the
// frame's camera (nodes or cells the probed pixel's ray enters before its hit in bright magenta, the others
// on viridis by how many of the frame's rays enter them), over a raster panel its 32x32 tiles (the probed
// pixel's tile bright); the probe's lines about the ray's walk. Each drawn segment is kept in overlays_ for
// the screenshot's description.
#include <imgui.h>
#include <algorithm>

#include "common/image/cost_image.h"
#include "common/shading/primitive_hit.h"
#include "common/step/cursor_outline.h"
#include "viewer/compare_colours.h"
#include "viewer/compare_tab.h"
#include "viewer/panel_facts.h"

namespace rastray::viewer {

namespace {
constexpr size_t kVisitRays = 4096;  // primary rays sampled for the overlay's visit counts

// What the structure's shapes are called, for the probe.
const char* shape_words(AccelStructure a) {
  switch (a) {
    case AccelStructure::Grid:
      return "non-empty cells";
    case AccelStructure::KdTree:
      return "kd-tree cells";
    case AccelStructure::Sphere:
      return "objects' spheres";
    case AccelStructure::Box:
      return "objects' boxes";
    default:
      return "BVH boxes";
  }
}
}  // namespace

void CompareTab::update_walk(int side) {
  const RenderResult& res = panels_[side]->result();
  std::optional<glm::ivec2> target = pinned_ ? pinned_ : hover_;
  const glm::ivec2 pixel = target.value_or(glm::ivec2(-1));
  const Scene& scene = *res.scene;
  const bool inside = pixel.x >= 0 && pixel.y >= 0 && pixel.x < scene.camera.width && pixel.y < scene.camera.height;
  PrimaryRay r = inside ? primary_ray(CameraFrame(scene.camera), pixel.x, pixel.y) : PrimaryRay{};
  // Up to the pixel's hit, as the probe found it (every rung finds the same one), or the far plane. The probe
  // comes a frame after the pixel does: the walk is redone then.
  const std::optional<PixelProbe>& probe = probes_[side];
  const double t_end =
      probe && probe->x == pixel.x && probe->y == pixel.y && probe->ray && probe->ray->hit ? probe->ray->t : r.t_max;
  ProbedWalk& w = walks_[side] ? *walks_[side] : walks_[side].emplace();
  if (w.scene == res.scene && w.pixel == pixel && w.accel == res.options.accel && w.t_end == t_end) return;
  w = ProbedWalk{};
  w.scene = res.scene;
  w.pixel = pixel;
  w.accel = res.options.accel;
  w.t_end = t_end;
  if (inside) w.walk = structure_.walk(r.ray, r.t_min, t_end);
}

void CompareTab::draw_structure(int side) {
  const RenderResult& res = panels_[side]->result();
  // A frame of another rung than the one chosen (its re-render is under way): no overlay until it comes, so
  // that the two panels never take turns rebuilding the one structure.
  if (!res.scene || !res.frame || res.options.accel != settings_.options[size_t(side)].accel) return;
  // Two raycasters on two rungs: the one structure is the right side's (never rebuilt by turns).
  if (side == 0 && settings_.options[0].accel != settings_.options[1].accel && panels_[1]->result().frame &&
      panels_[1]->result().renderer == res.renderer)
    return;
  structure_.update(res.scene, res.options.accel, settings_.options[size_t(side)].threads);
  update_walk(side);
  ProbedWalk& w = *walks_[side];
  std::vector<uint32_t> entered = w.walk.entered;
  std::sort(entered.begin(), entered.end());
  const CameraFrame cam(res.scene->camera);
  Visits& v = visits_[side];
  if (v.frame != res.frame || v.accel != res.options.accel) {
    v.counts = structure_.visits(*res.scene, *res.frame, kVisitRays);
    v.frame = res.frame;
    v.accel = res.options.accel;
  }
  std::vector<ScreenSegment> bright;
  auto& o = overlays_[side].segments;
  std::vector<StructureShape> shapes = structure_.shapes(settings_.structure.depth);
  w.shapes = shapes.size();
  w.entered_drawn = 0;
  for (const StructureShape& s : shapes) {
    std::vector<ScreenSegment> edges;
    if (s.sphere)
      outline_sphere(cam, s.centre, s.radius, edges);
    else
      outline_box(cam, s.lo, s.hi, edges);
    o.insert(o.end(), edges.begin(), edges.end());
    if (std::binary_search(entered.begin(), entered.end(), s.id)) {
      ++w.entered_drawn;
      bright.insert(bright.end(), edges.begin(), edges.end());
      continue;
    }
    // The others by how many of the frame's rays enter them: viridis on the log scale, fainter when fewer.
    auto it = v.counts.entered.find(s.id);
    double t = cost_position(it == v.counts.entered.end() ? 0 : it->second, v.counts.max);
    glm::u8vec3 c = viridis(t);
    draw_segments(rects_[side], edges, IM_COL32(c.r, c.g, c.b, int(90 + 165 * t)), 1.0f + float(t));
  }
  draw_segments(rects_[side], bright, kStructureEnteredColour, 2.0f);
}

void CompareTab::draw_tiles(int side) {
  const FrameBuffer* f = panels_[side]->frame();
  if (!f) return;
  std::vector<ScreenSegment> lines;
  for (int x = kRasterTileSize; x < f->width; x += kRasterTileSize) lines.push_back({{x, 0}, {x, f->height}});
  for (int y = kRasterTileSize; y < f->height; y += kRasterTileSize) lines.push_back({{0, y}, {f->width, y}});
  draw_segments(rects_[side], lines, kStructureColour, 1.0f);
  auto& o = overlays_[side].segments;
  o.insert(o.end(), lines.begin(), lines.end());
  std::optional<glm::ivec2> target = pinned_ ? pinned_ : hover_;
  if (!target) return;
  glm::ivec2 t0 = *target / kRasterTileSize * kRasterTileSize;
  glm::ivec4 tile(t0.x, t0.y, std::min(t0.x + kRasterTileSize, f->width) - 1,
                  std::min(t0.y + kRasterTileSize, f->height) - 1);
  overlay_box(side, tile, kStructureEnteredColour, 2.0f);
}

// The probe's lines about the structure: the tile of a raster panel, the probed ray's walk through a
// raytrace panel's structure. The walk is of the binary tree drawn (the BVH's teaching traversal); the render
// itself walks an 8-wide BVH, so its count of nodes (the probe's and the cost line's) is smaller: each of its
// nodes holds up to eight of these boxes.
FactList CompareTab::structure_facts(int side) const {
  FactList out;
  if (!settings_.structure.show || stepping_) return out;
  const std::string p = side == 0 ? "left." : "right.";
  const std::string& renderer = panels_[side]->result().renderer;
  if (renderer == "raster") {
    if (probed_pixel_)
      out.push_back(fact_line({"",
                               "tile (" + std::to_string(probed_pixel_->x / kRasterTileSize) + ", " +
                                   std::to_string(probed_pixel_->y / kRasterTileSize) + ") of " +
                                   std::to_string(kRasterTileSize) + "×" + std::to_string(kRasterTileSize) + " pixels",
                               "", "the rasterizer's tile that holds the probed pixel"},
                              4));
    return out;
  }
  if (renderer != "raytrace" || !walks_[side] || !structure_.built()) return out;
  const ProbedWalk& w = *walks_[side];
  Fact described{"", "structure: " + structure_.describe()};
  described.dim = true;
  out.push_back(fact_line(described, 5));
  if (w.pixel.x < 0 || w.accel == AccelStructure::None) return out;
  // A grid or kd-tree lists a primitive in every cell it overlaps: there the count is of listings.
  const bool repeats = w.accel == AccelStructure::Grid || w.accel == AccelStructure::KdTree;
  const bool bvh = w.accel == AccelStructure::Bvh || w.accel == AccelStructure::BvhMedian;
  std::string text = std::string(bvh ? "in the binary BVH drawn, " : "") + "up to its hit the ray enters " +
                     std::to_string(w.walk.entered.size()) + " " + shape_words(w.accel);
  if (w.accel != AccelStructure::Grid) text += ", misses " + std::to_string(w.walk.missed);
  text += "; " + std::to_string(w.walk.primitives) + (repeats ? " primitive listings" : " primitives") + " in them";
  if (bvh) text += " (the render's 8-wide BVH holds these boxes in fewer nodes)";
  out.push_back(fact_line({p + "walk.entered", text, "boxes",
                           "the boxes a closest-hit query cannot skip once it knows the hit: a lower bound of the "
                           "traversal of the tree drawn",
                           w.walk.entered.size()},
                          4));
  return out;
}

}  // namespace rastray::viewer
