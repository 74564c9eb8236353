#include "evogait/render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evogait::render {
namespace {

// fx = (W/2) / tan(hfov/2): 60 deg over 320 pixels is 277.13 pixels.
TEST(Scene, IntrinsicsFromTheHorizontalFieldOfView) {
  Camera c;
  c.horizontal_fov_rad = M_PI / 3;
  const Intrinsics k = IntrinsicsOf(c);
  EXPECT_NEAR(k.fx, 160.0 / std::tan(M_PI / 6), 1e-9);
  EXPECT_NEAR(k.fx, 277.128, 1e-3);
  EXPECT_DOUBLE_EQ(k.fy, k.fx);
  EXPECT_DOUBLE_EQ(k.cx, 160.0);
  EXPECT_DOUBLE_EQ(k.cy, 120.0);
}

// The optical frame looks along the camera's x axis, with x right and y down: a point ahead
// and to the left projects left of centre, one below projects low in the image.
TEST(Scene, OpticalFrameFollowsRep103) {
  Camera c;
  c.optical_in_world = OpticalFrame(Eigen::Isometry3d::Identity());
  const auto centre = Project(c, {2.0, 0.0, 0.0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 160.0, 1e-9);
  EXPECT_NEAR(centre->y(), 120.0, 1e-9);
  EXPECT_LT(Project(c, {2.0, 0.5, 0.0})->x(), 160.0);   // left (+y) -> smaller column
  EXPECT_GT(Project(c, {2.0, 0.0, -0.5})->y(), 120.0);  // down (-z) -> lower row
  EXPECT_FALSE(Project(c, {-1.0, 0.0, 0.0}));           // behind
}

// The field has its carpet and lines; the ball rests on the carpet.
TEST(Scene, FieldAndBall) {
  Scene s;
  AddSplField(s);
  AddBall(1.0, 0.5, s);
  ASSERT_GT(s.boxes.size(), 40u);
  EXPECT_NEAR(s.boxes[0].pose.translation().z() + s.boxes[0].size_m.z() / 2, 0.0,
              1e-12);  // carpet top at z = 0
  ASSERT_EQ(s.spheres.size(), 1u);
  EXPECT_NEAR(s.spheres[0].centre_m.z() - s.spheres[0].radius_m, 0.0, 1e-12);
  EXPECT_NEAR(s.spheres[0].radius_m, 0.05, 1e-12);
}

}  // namespace
}  // namespace evogait::render
