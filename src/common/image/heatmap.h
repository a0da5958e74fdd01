// Depth-difference heatmap: signed depth a - b on a diverging map, coverage and primitive-id
// mismatches in loud colours, and a colour bar with tick labels and a legend.
//
// Colours (the contract; tests check them exactly):
//   equal depth, both hit        mid grey   (128,128,128)
//   a - b > 0  (a farther)       grey -> red  (180,4,38)   interpolated in CIELAB
//   a - b < 0  (a nearer)        grey -> blue (59,76,192)  interpolated in CIELAB (Moreland's cool-warm ends)
//   hit in a only                magenta    (255,0,255)
//   hit in b only                yellow     (255,255,0)
//   both hit, primitive ids differ, |a - b| <= scale/1000   cyan (0,255,255)
//   missed by both               near black (16,16,16)
// depth_diff_image (the picture for people) also enlarges the loud marks (coverage and primitive
// mismatches) over neighbouring neutral pixels by mark_radius, so a lone pixel shows.
// Scale: symmetric symlog, t = log10(1 + |d|/d0) / log10(1 + scale/d0) with d0 = scale/1000, so
// three decades below the scale stay visible; |d| >= scale (or a non-finite d) saturates.
#pragma once
#include <glm/glm.hpp>
#include <string>

#include "common/image/framebuffer.h"
#include "common/image/image_io.h"

namespace rastray {

inline constexpr glm::u8vec3 kHeatEqual{128, 128, 128};
inline constexpr glm::u8vec3 kHeatPositiveEnd{180, 4, 38};
inline constexpr glm::u8vec3 kHeatNegativeEnd{59, 76, 192};
inline constexpr glm::u8vec3 kHeatOnlyA{255, 0, 255};
inline constexpr glm::u8vec3 kHeatOnlyB{255, 255, 0};
inline constexpr glm::u8vec3 kHeatPrimMismatch{0, 255, 255};
inline constexpr glm::u8vec3 kHeatMissBoth{16, 16, 16};
inline constexpr double kHeatLinearFraction = 1e-3;  // d0 = scale * kHeatLinearFraction

struct HeatmapOptions {
  double scale = 0;  // |a - b| that saturates; <= 0: auto_heatmap_scale(a, b)
  int mark_radius = -1;  // depth_diff_image only; < 0: height / 384 (2 px at 768 rows)
  std::string name_a = "a";  // names in the colour bar title and legend
  std::string name_b = "b";
};

// Position on the map, in [-1, 1], of a signed depth difference (symlog, see above).
double heatmap_position(double signed_diff, double scale);
// The diverging colour at position t in [-1, 1]: grey at 0, blue at -1, red at +1.
glm::u8vec3 diverging_color(double t);

// The largest finite |a - b| over pixels hit in both by the same primitive (hit: prim id set for
// framebuffers, finite depth for depth images); over all pixels hit in both if that is 0; 0 if none.
// Pixels where the primitives differ see two surfaces, so they saturate instead of setting the scale.
double auto_heatmap_scale(const FrameBuffer& a, const FrameBuffer& b);
double auto_heatmap_scale(const DepthImage& a, const DepthImage& b);

// The exact per-pixel map alone, the size of the inputs (sizes must agree, else InputError).
// scale <= 0 means auto_heatmap_scale(a, b). Coverage: prim id for framebuffers, finite depth for depth images.
Image8 depth_heatmap(const FrameBuffer& a, const FrameBuffer& b, double scale = 0);
Image8 depth_heatmap(const DepthImage& a, const DepthImage& b, double scale = 0);

// Appends a colour bar of the signed eye-depth difference a - b in scene units (ticks at 0, +-scale/1000 ..
// +-scale; the ends say "a farther", "a nearer"), titled with its names and unit, and a legend of grey (equal) and
// the special colours
// at the right of `heatmap`; the result is at least as tall as the heatmap.
Image8 with_colorbar(const Image8& heatmap, double scale, const HeatmapOptions& options = {});

// depth_heatmap with enlarged marks + with_colorbar, the scale from options (auto when <= 0).
Image8 depth_diff_image(const FrameBuffer& a, const FrameBuffer& b, const HeatmapOptions& options = {});
Image8 depth_diff_image(const DepthImage& a, const DepthImage& b, const HeatmapOptions& options = {});

}  // namespace rastray
