// Scenes the tests build: asset scenes at a chosen size, and small analytic scenes.
#pragma once
#include <string>
#include <vector>
#include <gtest/gtest.h>

#include "common/framebuffer.h"
#include "common/scene.h"

namespace rastray::test {

// The asset scene names under assets/scenes (without .json), "default" first.
std::vector<std::string> asset_scene_names();
// An asset scene (or "default") with its camera resized.
Scene asset_scene(const std::string& name, int width, int height);
// A camera-facing square of constant albedo at depth `distance`, lit by one light at the eye (no shadows).
Scene lit_square_scene(int width, int height, double distance);

// Are two framebuffers identical in colour, depth and primitive ids, bit for bit?
::testing::AssertionResult frames_identical(const FrameBuffer& a, const FrameBuffer& b);
// Any NaN in colour or depth?
bool has_nan(const FrameBuffer& f);

}  // namespace rastray::test
