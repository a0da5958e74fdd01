#include "viewer/options_panel.h"

#include <imgui.h>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <thread>

#include "common/shading/option_settings.h"
#include "renderers/renderers.h"

namespace rastray::viewer {

namespace {

// A combo over strings; true when the choice changed.
bool string_combo(const char* label, std::string& value, const std::vector<std::string>& options) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const std::string& o : options) {
      bool selected = o == value;
      if (ImGui::Selectable(o.c_str(), selected) && !selected) {
        value = o;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

template <class E>
bool enum_combo(const char* label, E& value, std::initializer_list<std::pair<E, const char*>> options) {
  const char* current = "?";
  for (auto& [v, name] : options)
    if (v == value) current = name;
  bool changed = false;
  if (ImGui::BeginCombo(label, current)) {
    for (auto& [v, name] : options) {
      if (ImGui::Selectable(name, v == value) && v != value) {
        value = v;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

// A combo over a ladder's names (kAccelNames, kRasterTraversalNames); true when the choice changed.
template <class E, size_t N>
bool names_combo(const char* label, E& value, const std::pair<E, std::string_view> (&names)[N]) {
  bool changed = false;
  if (ImGui::BeginCombo(label, std::string(name_of(value, names)).c_str())) {
    for (const auto& [v, name] : names)
      if (ImGui::Selectable(std::string(name).c_str(), v == value) && v != value) {
        value = v;
        changed = true;
      }
    ImGui::EndCombo();
  }
  return changed;
}

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

void scene_section(OptionsChange& change, const SceneCatalog& catalog, const SceneSummary& summary) {
  const auto& entries = catalog.entries();
  const char* current = summary.current < entries.size() ? entries[summary.current].label.c_str() : "?";
  if (ImGui::BeginCombo("scene", current)) {
    for (size_t i = 0; i < entries.size(); ++i)
      if (ImGui::Selectable(entries[i].label.c_str(), i == summary.current) && i != summary.current) change.scene = i;
    ImGui::EndCombo();
  }
  help_marker("The scenes under assets/scenes (the stress scenes as stress/...), any folder given by --scenes, and any scene or mesh (.json, .obj, .ply, .stl, .off, .gltf, .glb) dropped on this window.");
  if (summary.scene) {
    const Scene& s = *summary.scene;
    ImGui::Text("%zu triangles, %zu spheres, %zu lights", s.triangles.size(), s.spheres.size(), s.lights.size());
    if (!s.analytic.empty()) ImGui::Text("%zu tori, cylinders, capsules", s.analytic.size());
    std::string features;
    for (const std::string& f : feature_names(s.features())) features += (features.empty() ? "" : ", ") + f;
    ImGui::TextWrapped("uses: %s", features.empty() ? "nothing extra" : features.c_str());
  }
  if (!summary.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1));
    ImGui::TextWrapped("%s", summary.error.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::TextDisabled("drop a mesh or a .json scene here to add it");
  if (ImGui::Button(summary.camera_moved ? "Reset camera" : "Camera at home"))
    change.reset_camera = summary.camera_moved;
  help_marker(
      "On any panel: left drag orbits, right drag (or shift + left, or middle) pans, the wheel zooms; "
      "click pins the probe on a pixel.");
}

void loops_section(CompareSettings& s, RenderOptions& o, OptionsChange& change) {
  std::vector<std::string> names = renderer_names();
  change.rerender |= string_combo("left", s.left, names);
  change.rerender |= string_combo("right", s.right, names);
  if (ImGui::Button("Swap sides")) {
    std::swap(s.left, s.right);
    std::swap(s.show_left, s.show_right);
    change.rerender = true;
  }
  change.rerender |= ImGui::Checkbox("naive loops progressively", &s.progressive);
  help_marker(
      "The naive loops take seconds: with this on they render a few rows at a time and the panel fills "
      "in as they go (the naive rasterizer's rows without shadows until its shadow pass at the end).");
  change.rerender |= names_combo("acceleration", o.accel, kAccelNames);
  help_marker(
      "The raycaster's (raytrace) ladder: every primitive; a bounding sphere or box per object first; a "
      "uniform grid; an SAH kd-tree; a BVH split at the object median; the binned-SAH BVH. Same image on "
      "every rung; show \"cost\" to see the work per pixel, tick \"structure\" to see the structure.");
  change.rerender |= names_combo("traversal", o.raster_traversal, kRasterTraversalNames);
  help_marker(
      "Rasterizer (raster): how its pixel loop finds a triangle's pixels: every pixel of the screen per "
      "triangle, its bounding box, 32x32 tiles with whole-tile rejection, or coarse-to-fine blocks.");
  int max_threads = int(std::max(1u, std::thread::hardware_concurrency())) * 2;
  if (ImGui::SliderInt("threads", &s.options[0].threads, 0, max_threads,
                       s.options[0].threads == 0 ? "all cores" : "%d")) {
    s.options[1].threads = s.options[0].threads;  // both sides: a time compares the loops, not the thread counts
    change.rerender = true;
  }
}

void image_section(CompareSettings& s, OptionsChange& change, const Scene* scene) {
  struct Size {
    int w, h;
  };
  static constexpr Size kSizes[] = {{0, 0},     {160, 120}, {256, 256}, {320, 240},
                                    {512, 512}, {640, 480}, {800, 600}, {1024, 768}};
  char current[64];
  auto label = [&](const Size& z, char* out, size_t n) {
    if (z.w == 0 && scene)
      std::snprintf(out, n, "the scene's (%dx%d)", scene->camera.width, scene->camera.height);
    else if (z.w == 0)
      std::snprintf(out, n, "the scene's");
    else
      std::snprintf(out, n, "%dx%d", z.w, z.h);
  };
  label({s.width, s.height}, current, sizeof current);
  if (ImGui::BeginCombo("resolution", current)) {
    for (const Size& z : kSizes) {
      char name[64];
      label(z, name, sizeof name);
      bool selected = z.w == s.width && z.h == s.height;
      if (ImGui::Selectable(name, selected) && !selected) {
        s.width = z.w;
        s.height = z.h;
        change.rerender = true;
      }
    }
    ImGui::EndCombo();
  }
  std::initializer_list<std::pair<ShowMode, const char*>> shows = {{ShowMode::Color, "colour"},
                                                                   {ShowMode::Depth, "depth"},
                                                                   {ShowMode::PrimitiveIds, "primitive ids"},
                                                                   {ShowMode::Cost, "cost (work per pixel)"}};
  change.show_changed |= enum_combo("show left", s.show_left, shows);
  change.show_changed |= enum_combo("show right", s.show_right, shows);
  help_marker(
      "cost: per pixel, the tests the loop spent there (primitive tests and node or cell visits of the "
      "pixel's ray and its shadow rays; the rasterizer's edge and depth tests), on viridis over a log "
      "scale. Switching to it re-renders with the cost maps on.");
  change.show_changed |= ImGui::Checkbox("structure", &s.structure.show);
  help_marker(
      "Over the raycaster's panel, its acceleration structure projected: the BVH's or kd-tree's nodes at "
      "the chosen depth, the grid's non-empty cells, the objects' boxes or spheres; bright where the probed "
      "pixel's ray enters them before its hit. Over the rasterizer's panel, its 32x32 tiles.");
  const AccelStructure a = s.options[1].accel;
  if (s.structure.show && (a == AccelStructure::KdTree || a == AccelStructure::BvhMedian || a == AccelStructure::Bvh))
    change.show_changed |= ImGui::SliderInt("structure depth", &s.structure.depth, 0, kMaxStructureDepth);
  change.show_changed |= enum_combo(
      "panel size", s.zoom,
      {{PanelZoom::Fit, "fit the window"},
       {PanelZoom::Fill, "fill (whole factors)"},
       {PanelZoom::Actual, "1:1 pixels"},
       {PanelZoom::Double, "2:1 pixels"}});
}

// Tori, cylinders and capsules: the rasterizer's tessellation, the raycaster's root finder and bound.
void analytic_section(RenderOptions& o, OptionsChange& change) {
  change.rerender |=
      ImGui::SliderInt("tessellation", &o.tessellation, 0, 1024, o.tessellation == 0 ? "auto" : "%d");
  help_marker(
      "The rasterizer (and gl) draw tori, cylinders and capsules as this many segments around their axis "
      "(and spheres, unless sphere segments is set); auto keeps the chords within 0.02 px. Lower it and the "
      "silhouettes turn into polygons: the coverage mismatches the diff calls tessellation.");
  change.rerender |= names_combo("root finder", o.roots.method, kRootFinderNames);
  help_marker(
      "Raycaster: how the torus's quartic is solved along the ray. isolate (default): the derivative's roots "
      "split the chord into pieces with one root each, tangent roots kept; closed-form: Ferrari's formula in "
      "double (cancels near tangents); sturm: a Sturm sequence counts roots, bisection separates them; "
      "newton: from the bound's entry, no isolation (lands on far roots); march: sphere tracing (misses "
      "grazing rays when the steps run out).");
  change.rerender |= names_combo("bound", o.roots.bound, kRootBoundNames);
  help_marker(
      "Raycaster: the volume a torus ray is clipped to before any root finding: none, the bounding sphere "
      "(R + r) or the box (R + r wide, r high, tighter for a thin torus). A ray that misses it costs nothing.");
  if (o.roots.method == geometry::RootFinder::Newton || o.roots.method == geometry::RootFinder::March)
    change.rerender |= ImGui::SliderInt("root steps", &o.roots.max_steps, 4, 4096, "%d", ImGuiSliderFlags_Logarithmic);
}

// Which side the variants go to: both (the right follows the left), the left or the right alone; and what
// each side has that the other has not.
void sides_choice(CompareSettings& s, OptionsChange& change) {
  ImGui::TextUnformatted("set for");
  for (auto [side, name] : {std::pair{2, "both"}, std::pair{0, "left"}, std::pair{1, "right"}}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(name, s.variants_for == side) && s.variants_for != side) {
      s.variants_for = side;
      if (side == 2 && !(s.options[1] == s.options[0])) {
        s.options[1] = s.options[0];  // both again: the right takes the left's settings
        change.rerender = true;
      }
    }
  }
  help_marker(
      "both: a change goes to the two loops. left or right: to that side alone, so one renderer can run with "
      "two settings side by side (e.g. raytrace and raytrace with shadow epsilon 0 on the left only).");
  for (int side = 0; side < 2; ++side) {
    std::string own = settings_words(s.options[size_t(side)], s.options[size_t(1 - side)]);
    if (!own.empty()) ImGui::TextWrapped("%s only: %s", side == 0 ? "left" : "right", own.c_str());
  }
}

void variants_section(RenderOptions& o, OptionsChange& change) {
  change.rerender |= enum_combo("ray-triangle", o.ray_triangle,
                                {{RayTriangleMethod::Watertight, "watertight (Woop et al.)"},
                                 {RayTriangleMethod::MollerTrumbore, "Moller-Trumbore"},
                                 {RayTriangleMethod::Planar, "planar (plane, then inside)"}});
  change.rerender |= enum_combo("precision", o.precision, {{Precision::Double, "double"}, {Precision::Float, "float"}});
  change.rerender |= enum_combo("texture filter", o.texture_filter,
                                {{TextureFilter::Bilinear, "bilinear"}, {TextureFilter::Nearest, "nearest"}});
  change.rerender |= enum_combo("shadow rays", o.shadow_offset,
                                {{ShadowOffset::Bound, "off by the error bound"}, {ShadowOffset::Epsilon, "at t = ε"}});
  help_marker(
      "Raycaster: where shadow rays start. Error bound (default): off the surface by the bound on the hit "
      "point's rounding, from t = 0, right at any distance from the origin. ε: from the point itself, "
      "skipping t < ε (scaled by the hit point's magnitude unless fixed): too small and the surface "
      "shadows itself (shadow acne), too large and shadows come loose.");
  if (o.shadow_offset == ShadowOffset::Epsilon) {
    float eps = float(o.shadow_epsilon);
    if (ImGui::SliderFloat("shadow ε", &eps, 1e-8f, 1e-1f, "%.1e", ImGuiSliderFlags_Logarithmic)) {
      o.shadow_epsilon = eps;
      change.rerender = true;
    }
    bool fixed = !o.shadow_epsilon_scaled;
    if (ImGui::Checkbox("ε fixed (not scaled)", &fixed)) {
      o.shadow_epsilon_scaled = !fixed;
      change.rerender = true;
    }
  }
  float bias = float(o.shadow_bias);
  if (ImGui::SliderFloat("shadow bias", &bias, 1e-7f, 1e-1f, "%.1e", ImGuiSliderFlags_Logarithmic)) {
    o.shadow_bias = bias;
    change.rerender = true;
  }
  help_marker(
      "Rasterizer: the shadow map's depth comparison tolerance, relative to the light-space depth: its "
      "tolerance against acne, as ε is the raycaster's. With the normal offset below it the map shows no "
      "acne even at bias 0; set both to 0 to see the map's own acne.");
  float offset = float(o.shadow_normal_offset);
  if (ImGui::SliderFloat("normal offset", &offset, 0.0f, 8.0f, "%.2f texels")) {
    o.shadow_normal_offset = offset;
    change.rerender = true;
  }
  help_marker(
      "Rasterizer: each shadow-map lookup starts this many texels off the surface along its normal "
      "(default 1.5), so a texel's footprint never reaches back into the surface at grazing light.");
  change.rerender |= enum_combo("shadow map", o.shadow_map_size,
                                {{0, "auto"}, {256, "256"}, {512, "512"}, {1024, "1024"}, {2048, "2048"}});
  change.rerender |=
      ImGui::SliderInt("sphere segments", &o.sphere_segments, 0, 256, o.sphere_segments == 0 ? "auto" : "%d");
  help_marker("The rasterizer draws spheres as a tessellation; auto keeps the chords within 0.02 px.");
  analytic_section(o, change);
  change.rerender |= enum_combo("edge functions", o.edge_functions,
                                {{EdgeFunctions::Double, "double (exact)"},
                                 {EdgeFunctions::Float, "float"},
                                 {EdgeFunctions::Fixed4, "fixed, 4 bits"},
                                 {EdgeFunctions::Fixed8, "fixed, 8 bits"}});
  help_marker(
      "Rasterizer: how the pixel centre's side of each edge is computed. Double is exact and "
      "antisymmetric; fixed point snaps the vertices to a 1/16 or 1/256 pixel grid (4 or 8 sub-pixel "
      "bits) and is exact in integers, so both watertight; plain float can crack or double-draw a "
      "shared edge through pixel centres.");
  change.rerender |= ImGui::Checkbox("top-left rule", &o.top_left_rule);
  help_marker("Rasterizer: off, a pixel centre exactly on an edge counts for both triangles sharing it (double hits).");
  change.rerender |= ImGui::Checkbox("perspective-correct", &o.perspective_correct);
  help_marker(
      "Rasterizer: off, texture coordinates and normals are interpolated affinely on the screen (the "
      "texture swims on surfaces at an angle); depth stays correct.");
  change.rerender |= enum_combo("depth buffer", o.depth_format,
                                {{DepthFormat::EyeDouble, "eye depth (double)"},
                                 {DepthFormat::Float, "float z"},
                                 {DepthFormat::ReversedFloat, "reversed float z"},
                                 {DepthFormat::Int24, "24-bit integer z"}});
  help_marker(
      "Rasterizer: what the depth test compares. Window z in float or 24 bits runs out of precision far "
      "from the near plane (z-fighting); reversed float z keeps it.");
}

void diff_section(CompareSettings& s, OptionsChange& change, double scale_in_use) {
  DiffSettings& d = s.diff;
  int mode = int(d.mode);
  change.show_changed |= ImGui::RadioButton("depth", &mode, int(DiffMode::SignedDepth));
  ImGui::SameLine();
  change.show_changed |= ImGui::RadioButton("colour", &mode, int(DiffMode::Color));
  ImGui::SameLine();
  change.show_changed |= ImGui::RadioButton("mismatch", &mode, int(DiffMode::Mismatches));
  change.show_changed |= ImGui::RadioButton("who is right", &mode, int(DiffMode::Referee));
  ImGui::SameLine();
  change.show_changed |= ImGui::RadioButton("shadows", &mode, int(DiffMode::Shadows));
  help_marker(
      "The exact referee, once both frames are final: each pixel where the two loops show different "
      "primitives or shadows, coloured by why they differ, and which side is right there (what the "
      "pixel's ray exactly hits first, or the exact shadow rays). shadows: lit or in shadow on each side, in "
      "the side's colour where only that side is in shadow (the depth diff cannot show these).");
  d.mode = DiffMode(mode);
  if (d.mode == DiffMode::SignedDepth) {
    change.show_changed |= ImGui::Checkbox("automatic scale", &d.auto_scale);
    help_marker(
        "Automatic: the largest depth difference where both loops see the same primitive; "
        "pixels that see different surfaces saturate.");
    float scale = float(d.auto_scale || !(d.scale > 0) ? scale_in_use : d.scale);
    ImGui::BeginDisabled(d.auto_scale);
    if (ImGui::SliderFloat("saturates at", &scale, 1e-7f, 10.0f, "%.2e", ImGuiSliderFlags_Logarithmic)) {
      d.scale = scale;
      change.show_changed = true;
    }
    ImGui::EndDisabled();
  } else if (d.mode == DiffMode::Color) {
    change.show_changed |=
        ImGui::SliderFloat("gain", &d.color_gain, 1.0f, 64.0f, "x%.0f", ImGuiSliderFlags_Logarithmic);
  }
}

}  // namespace

OptionsChange draw_options_panel(CompareSettings& settings, const SceneCatalog& catalog, const SceneSummary& summary,
                                 double depth_scale, float ui_scale) {
  OptionsChange change;
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.58f);
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) scene_section(change, catalog, summary);
  // The side the Variants (and the ladders' rungs) go to; "both" edits the left and copies it to the right.
  RenderOptions& edited = settings.options[settings.variants_for == 1 ? 1 : 0];
  if (ImGui::CollapsingHeader("Loops", ImGuiTreeNodeFlags_DefaultOpen)) loops_section(settings, edited, change);
  if (ImGui::CollapsingHeader("Image", ImGuiTreeNodeFlags_DefaultOpen)) image_section(settings, change, summary.scene);
  if (ImGui::CollapsingHeader("Variants", ImGuiTreeNodeFlags_DefaultOpen)) {
    sides_choice(settings, change);
    variants_section(edited, change);
  }
  if (settings.variants_for == 2) settings.options[1] = settings.options[0];
  if (ImGui::CollapsingHeader("Diff", ImGuiTreeNodeFlags_DefaultOpen)) diff_section(settings, change, depth_scale);
  if (ImGui::CollapsingHeader("Classroom", ImGuiTreeNodeFlags_DefaultOpen)) {
    float scale = ui_scale;
    ImGui::SliderFloat("UI scale", &scale, 0.75f, 3.0f, "%.2f");
    if (ImGui::IsItemDeactivatedAfterEdit()) change.ui_scale = scale;
    for (float preset : {1.0f, 1.5f, 2.0f}) {
      char label[16];
      std::snprintf(label, sizeof label, "%.1fx", preset);
      if (ImGui::Button(label)) change.ui_scale = preset;
      ImGui::SameLine();
    }
    ImGui::NewLine();
  }
  ImGui::PopItemWidth();
  return change;
}

}  // namespace rastray::viewer
