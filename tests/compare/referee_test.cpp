// The referee's exact first hit on hand-made scenes: a miss is no tie, a ray exactly through a shared edge is
// an edge tie (given to the triangle the tie rule picks), exactly coplanar overlaps are depth ties (to the
// lower id), and a plane lifted by 1e-6 is not.
#include "compare/referee.h"

#include <gtest/gtest.h>

#include "common/scene/load/scene_loader.h"

namespace rastray {
namespace {

Scene parse(const std::string& json) { return parse_scene_json(json, ".", "t.json"); }

// A 5x5 camera looking down -z at the origin from z = 5: pixel (2, 2)'s centre ray is the axis x = y = 0.
std::string camera() { return R"("camera": {"eye": [0,0,5], "target": [0,0,0], "width": 5, "height": 5})"; }

TEST(Referee, AMissIsNotATie) {
  Scene s = parse(R"({"meshes": [{"positions": [[3,3,0],[4,3,0],[3,4,0]], "triangles": [[0,1,2]]}], )" + camera() + "}");
  VisibilityReferee r(s, CameraFrame(s.camera));
  ExactHit h = r.first_hit(2, 2);
  EXPECT_EQ(h.prim, kNoPrim);
  EXPECT_FALSE(h.tie());
}

TEST(Referee, SharedEdgeThroughTheCentreIsAnEdgeTie) {
  Scene s = parse(R"({"meshes": [{"positions": [[0,-1,0],[0,1,0],[-1,0,0],[1,0,0]], "triangles": [[0,1,2],[1,0,3]]}], )" +
                  camera() + "}");
  VisibilityReferee r(s, CameraFrame(s.camera));
  ExactHit on = r.first_hit(2, 2);
  EXPECT_TRUE(on.edge_tie);
  EXPECT_NE(on.prim, kNoPrim);
  ExactHit beside = r.first_hit(1, 2);  // a pixel to the left: inside triangle 0 only
  EXPECT_EQ(beside.prim, 0u);
  EXPECT_FALSE(beside.tie());
  EXPECT_EQ(r.judge(1, 2, 0, 1), Verdict::LeftRight);
  EXPECT_EQ(r.judge(1, 2, kNoPrim, 0), Verdict::RightRight);
  EXPECT_EQ(r.judge(1, 2, kNoPrim, 1), Verdict::BothWrong);
  EXPECT_EQ(r.judge(2, 2, 0, 1), Verdict::Tie);
}

TEST(Referee, ExactlyCoplanarOverlapIsADepthTieLiftedIsNot) {
  auto overlap = [](const std::string& z) {
    return parse(R"({"meshes": [{"positions": [[-2,-2,0],[2,-2,0],[0,2,0],[-2,-1,)" + z + R"(],[2,-1,)" + z +
                 R"(],[0,3,)" + z + R"(]], "triangles": [[0,1,2],[3,4,5]]}], )" + camera() + "}");
  };
  Scene flat = overlap("0");
  ExactHit h = VisibilityReferee(flat, CameraFrame(flat.camera)).first_hit(2, 2);
  EXPECT_TRUE(h.depth_tie);
  EXPECT_EQ(h.prim, 0u);  // the lower id, as every loop breaks it
  Scene lifted = overlap("1e-6");
  h = VisibilityReferee(lifted, CameraFrame(lifted.camera)).first_hit(2, 2);
  EXPECT_FALSE(h.tie());
  EXPECT_EQ(h.prim, 1u);  // a millionth nearer the eye
}

}  // namespace
}  // namespace rastray
