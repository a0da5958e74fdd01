// The viewer's mouse camera: orbit keeps the distance and the up side, pan moves eye and target together,
// zoom moves toward the target, and the clip planes follow.
#include <gtest/gtest.h>

#include <cmath>

#include "viewer/orbit_camera.h"

namespace rastray::viewer {
namespace {

Camera home() {
  Camera c;
  c.eye = {0, 2, 5};
  c.target = {0, 0.5, 0};
  c.near_plane = 0.1;
  c.far_plane = 100;
  return c;
}

TEST(ViewerOrbitCamera, OrbitKeepsTheDistanceAndTheTarget) {
  OrbitCamera cam(home());
  double d = cam.distance();
  cam.orbit(120, 40, 480);
  EXPECT_NEAR(cam.distance(), d, 1e-12 * d);
  EXPECT_EQ(cam.camera().target, home().target);
  EXPECT_TRUE(cam.moved());
}

TEST(ViewerOrbitCamera, DraggingAcrossThePanelHeightTurnsHalfway) {
  OrbitCamera cam(home());
  cam.orbit(480, 0, 480);  // 180 degrees about up: the eye goes to the other side
  EXPECT_NEAR(cam.camera().eye.x, 0, 1e-9);
  EXPECT_NEAR(cam.camera().eye.z, -5, 1e-9);
  EXPECT_NEAR(cam.camera().eye.y, 2, 1e-9);
}

TEST(ViewerOrbitCamera, DraggingDownLiftsTheEyeButNeverOverThePole) {
  OrbitCamera cam(home());
  double y0 = cam.camera().eye.y;
  cam.orbit(0, 20, 480);
  EXPECT_GT(cam.camera().eye.y, y0);
  cam.orbit(0, 100000, 480);
  glm::dvec3 offset = glm::normalize(cam.camera().eye - cam.camera().target);
  EXPECT_LT(offset.y, std::cos(0.5 * M_PI / 180));  // stops about a degree short of straight above
  EXPECT_GT(offset.y, 0.99);
}

TEST(ViewerOrbitCamera, PanMovesEyeAndTargetTogether) {
  OrbitCamera cam(home());
  glm::dvec3 offset = home().eye - home().target;
  cam.pan(30, -10, 480);
  EXPECT_NEAR(glm::length(cam.camera().eye - cam.camera().target - offset), 0, 1e-12);
  EXPECT_LT(cam.camera().target.x, 0);  // dragging right moves the scene right: the camera goes left
}

TEST(ViewerOrbitCamera, ZoomApproachesAndTheFarPlaneFollowsOut) {
  OrbitCamera cam(home());
  double d = cam.distance();
  cam.zoom(1);
  EXPECT_NEAR(cam.distance(), 0.85 * d, 1e-12);
  cam.zoom(-10);
  EXPECT_GT(cam.distance(), d);
  EXPECT_GT(cam.camera().far_plane, home().far_plane);
  cam.reset(home());
  EXPECT_FALSE(cam.moved());
}

}  // namespace
}  // namespace rastray::viewer
