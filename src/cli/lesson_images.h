// A lesson step's panels as pictures, drawn on the CPU from the headless renders for the handout: the same
// views the viewer draws on the GPU (its shaders/viewer_*.frag and diff modes), frame-sized, then marked (the
// probe's pixel, the highlighted region and class) and enlarged for slides.
#pragma once
#include <string>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"
#include "compare/mismatch.h"
#include "viewer/lesson.h"

namespace rastray::cli {

// A loop panel: "colour", "depth" (near bright, far dark), "ids" (a colour per primitive) or "cost" (viridis
// over a log scale up to `cost_max`, shared by both sides as compare's cost images are).
Image8 loop_picture(const FrameBuffer& frame, const std::string& show, uint32_t cost_max);
// The largest total cost of a pixel of the frame (0: it recorded no cost map).
uint32_t frame_cost_max(const FrameBuffer& frame);
// The diff panel: "depth" (signed, heatmap.h's map), "colour" (largest channel difference x8), "mismatch"
// (coverage and primitive mismatches over a dimmed left), "referee" (mismatch_classes.png's overlay; with a
// highlighted class only that class, in the viewer's highlight yellow) or "shadows" (shadow_view.h).
// `classes` may be null (stepping).
Image8 diff_picture(const FrameBuffer& left, const FrameBuffer& right, const std::string& mode,
                    const MismatchReport* classes, const std::string& highlight_class);
// Each pixel as a zoom x zoom block.
Image8 enlarged(const Image8& frame_sized, int zoom);
// The marks over a picture enlarged `zoom` times: the highlighted region's outline and the probe's pixel in
// a box (both given in frame pixels).
void add_marks(Image8& zoomed, int zoom, const viewer::LessonStep& s);
// The whole-number zoom that makes a `width`-pixel frame about 480 pixels wide for a slide (at least 1).
int slide_zoom(int width);

}  // namespace rastray::cli
