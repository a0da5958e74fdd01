// The probe's readout for one panel: the pixel, what the frame holds there, and what the loop computed
// there (edge functions for the rasterizer; hit t and tests for the ray-testing loops).
#pragma once
#include "viewer/probe.h"

struct ImFont;

namespace rastray::viewer {

void draw_probe(const PixelProbe& probe, const Scene* scene, ImFont* mono);

}  // namespace rastray::viewer
