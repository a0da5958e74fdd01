// Panels side by side, each under a caption band: "raster | raytrace | depth diff".
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image_io.h"

namespace rastray {

// Where side_by_side puts one panel and its caption, in pixels of the output image.
struct PanelPlace {
  int column_x = 0, column_width = 0;  // the panel's column: as wide as its image or its caption, the wider
  int image_x = 0, image_y = 0;  // the image's top-left, centred in its column under the band
  int font_scale = 1;
  std::vector<std::string> lines;  // the caption, wrapped at spaces when one line does not fit
  int text_x = 0, text_y = 0, text_width = 0, text_height = 0;  // the extent of the caption's text
};
struct SideBySideLayout {
  int width = 1, height = 1, band_height = 0;
  std::vector<PanelPlace> panels;
};

// How captions fit: wrapped and never clipped (compare's images), or on one line clipped to the panel so that
// the picture's size depends on the panels alone (step's frames, which a GIF needs all of one size).
enum class CaptionFit { Wrap, ClipToPanel };

// The layout for panels of these sizes and captions: the font scales with the tallest panel (768 rows: 3)
// and shrinks down to 1 to fit a narrow panel; then (Wrap) the caption wraps at spaces, and a word wider
// than its panel widens the column, so no caption is ever clipped.
SideBySideLayout side_by_side_layout(const std::vector<std::pair<std::string, glm::ivec2>>& panels,
                                     CaptionFit fit = CaptionFit::Wrap);

// Panels left to right, tops aligned, a small gap between them; above each panel a dark band with its
// caption in white (side_by_side_layout).
Image8 side_by_side(const std::vector<std::pair<std::string, Image8>>& panels, CaptionFit fit = CaptionFit::Wrap);

}  // namespace rastray
