// Scenes the tests build: asset scenes at a chosen size, and small analytic scenes.
#pragma once
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"

namespace rastray::test {

// The asset scene names under assets/scenes (without .json), "default" first.
std::vector<std::string> asset_scene_names();
// An asset scene (or "default") with its camera resized.
Scene asset_scene(const std::string& name, int width, int height);
// A stress scene (assets/scenes/stress/NAME.json), its camera resized when width > 0.
Scene stress_scene(const std::string& name, int width = 0, int height = 0);
// A camera whose screen is n x n pixels mapping the plane z = 0 one unit per pixel, (0, 0) top-left: eye at
// (n/2, n/2, -d) looking down +z with up = -y, so right = +x and screen y grows with world y.
CameraFrame pixel_camera(int n);
// A camera-facing square of constant albedo at depth `distance`, lit by one light at the eye (no shadows).
Scene lit_square_scene(int width, int height, double distance);

// Are two framebuffers identical in colour, depth and primitive ids, bit for bit?
::testing::AssertionResult frames_identical(const FrameBuffer& a, const FrameBuffer& b);
// Any NaN in colour or depth?
bool has_nan(const FrameBuffer& f);

}  // namespace rastray::test
