// The display and heatmap shaders (shaders/display.*, shaders/heatmap.frag) run headless on frames and read
// back: what the viewer will show, checkable against common/'s encode_srgb and depth_heatmap.
#pragma once
#include "common/image/framebuffer.h"
#include "common/image/image_io.h"

namespace rastray::glref {

// A frame's linear colour through display.frag: 8-bit sRGB, row 0 on top.
Image8 display_image(const FrameBuffer& frame);
// The per-pixel depth-difference heatmap of a and b through heatmap.frag (no enlarged marks, no colour
// bar); scale <= 0 means auto_heatmap_scale(a, b). Sizes must agree (else InputError).
Image8 heatmap_image(const FrameBuffer& a, const FrameBuffer& b, double scale = 0);

}  // namespace rastray::glref
