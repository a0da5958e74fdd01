// The GL reference renderer: the Scene drawn by Mesa (OSMesa, offscreen, llvmpipe) with the GLSL in
// shaders/ -- the same camera, Blinn-Phong, textures and cube shadow maps as the software rasterizer --
// read back into a FrameBuffer (linear colour, eye-space depth, primitive ids) that diffs like any other.
#pragma once
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::glref {

struct GlFrame {
  FrameBuffer frame;  // counters: depth_tests_passed (GL_SAMPLES_PASSED), triangles_setup (drawn)
  std::vector<std::string> notes;  // GL strings, depth bits and quantization, shadows, shader origin, timings
};

// Creates an OSMesa context on the calling thread for the duration of the call and leaves no context current
// afterwards. libOSMesa and libGL share Mesa's per-thread dispatch, so a caller with its own GL context
// (the viewer's GLFW window) should call this from a worker thread, not the thread that draws. Throws
// std::runtime_error when GL is unusable (no OSMesa context, a shader missing or not compiling, a frame
// larger than GL allows). Mesa picks its driver from GALLIUM_DRIVER (default llvmpipe), once per process.
GlFrame render(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::glref
