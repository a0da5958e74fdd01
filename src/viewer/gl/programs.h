// The viewer's GLSL programs, made once the GL context exists. All draw a full-viewport triangle with
// shaders/display.vert; the fragment shaders are the GL reference's display.frag and heatmap.frag and the
// viewer's own viewer_depth, viewer_prim, viewer_color_diff and viewer_mismatch.
#pragma once
#include "viewer/gl/shader_program.h"

namespace rastray::viewer::gl {

struct Programs {
  Programs();  // throws std::runtime_error with the compile log when a shader fails

  ShaderProgram display;  // linear colour -> 8-bit sRGB, as the PNGs are encoded
  ShaderProgram depth;  // eye depth as grey
  ShaderProgram prim;  // primitive ids in hashed colours
  ShaderProgram heatmap;  // signed depth difference, coverage and primitive mismatches (heatmap.h's map)
  ShaderProgram color_diff;  // per-pixel colour difference
  ShaderProgram mismatch;  // coverage and primitive-id mismatches over a dimmed image
};

}  // namespace rastray::viewer::gl
