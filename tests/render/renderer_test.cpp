// Real offscreen rendering through EGL (llvmpipe here): colours, image orientation, aspect and
// depth, checked against projections computed independently of OpenGL.
#include "evogait/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "evogait/common/error.h"

namespace evogait::render {
namespace {

std::array<int, 3> Pixel(const std::vector<std::uint8_t>& img, const Camera& c, int col, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(c.width) +
                         static_cast<std::size_t>(col)) *
                        3;
  return {img[i], img[i + 1], img[i + 2]};
}

bool Reddish(const std::array<int, 3>& p) {
  return p[0] > 90 && p[1] < 40 && p[2] < 40;
}
bool Bluish(const std::array<int, 3>& p) {
  return p[2] > 90 && p[0] < 40 && p[1] < 40;
}

Box Cube(Eigen::Vector3d centre, double edge, Eigen::Vector3f rgb) {
  Box b;
  b.pose.translation() = centre;
  b.size_m = Eigen::Vector3d::Constant(edge);
  b.rgb = rgb;
  return b;
}

Camera LookingAlongX() {
  Camera c;
  c.optical_in_world = OpticalFrame(Eigen::Isometry3d::Identity());
  return c;
}

Renderer& Shared() {
  static Renderer r;
  return r;
}

TEST(Renderer, ReportsItsDevice) {
  EXPECT_FALSE(Shared().device().empty());
}

// Rows come top first: a red cube above the optical axis lands in the upper half, a blue one
// below it in the lower half, each where the pinhole projection puts it.
TEST(Renderer, RowsAreTopFirstAndShapesLandWhereTheyProject) {
  const Camera c = LookingAlongX();
  Scene s;
  const Eigen::Vector3d up(3.0, 0.4, 0.4), down(3.0, -0.4, -0.4);
  s.boxes.push_back(Cube(up, 0.2, {1, 0, 0}));
  s.boxes.push_back(Cube(down, 0.2, {0, 0, 1}));
  const auto img = Shared().Render(s, c);
  ASSERT_EQ(img.size(), 320u * 240u * 3u);
  const auto pu = *Project(c, up), pd = *Project(c, down);
  EXPECT_LT(pu.y(), 120);
  EXPECT_LT(pu.x(), 160);  // +y is left
  EXPECT_TRUE(Reddish(Pixel(img, c, static_cast<int>(pu.x()), static_cast<int>(pu.y()))));
  EXPECT_TRUE(Bluish(Pixel(img, c, static_cast<int>(pd.x()), static_cast<int>(pd.y()))));
  EXPECT_FALSE(Reddish(Pixel(img, c, 160, 120)));  // the sky in the middle
}

// Square pixels: a sphere's image is as wide as it is tall, at both aspect ratios.
TEST(Renderer, AspectRatioIsRight) {
  for (auto [w, h] : {std::pair{320, 240}, std::pair{200, 300}}) {
    Camera c = LookingAlongX();
    c.width = w;
    c.height = h;
    Scene s;
    s.spheres.push_back(Sphere{{2.0, 0, 0}, 0.3, {1, 0, 0}});
    const auto img = Shared().Render(s, c);
    int min_col = w, max_col = -1, min_row = h, max_row = -1;
    for (int row = 0; row < h; ++row)
      for (int col = 0; col < w; ++col)
        if (Reddish(Pixel(img, c, col, row))) {
          min_col = std::min(min_col, col);
          max_col = std::max(max_col, col);
          min_row = std::min(min_row, row);
          max_row = std::max(max_row, row);
        }
    ASSERT_GE(max_col, 0);
    EXPECT_NEAR(max_col - min_col, max_row - min_row, 2) << w << "x" << h;
    // Its angular size: 2 * asin(0.3 / 2) seen through fx pixels per unit of tangent.
    const double expected = 2 * IntrinsicsOf(c).fx * std::tan(std::asin(0.3 / 2.0));
    EXPECT_NEAR(max_col - min_col + 1, expected, 3);
  }
}

// Depth is tested: the nearer cube hides the farther whichever is drawn first.
TEST(Renderer, NearerShapesHideFartherOnes) {
  const Camera c = LookingAlongX();
  for (bool near_first : {true, false}) {
    Scene s;
    const Box near = Cube({2.0, 0, 0}, 0.3, {1, 0, 0}), far = Cube({4.0, 0, 0}, 1.0, {0, 0, 1});
    s.boxes = near_first ? std::vector<Box>{near, far} : std::vector<Box>{far, near};
    const auto img = Shared().Render(s, c);
    EXPECT_TRUE(Reddish(Pixel(img, c, 160, 120))) << near_first;
    const auto beside = *Project(c, {4.0, 0.35, 0.0});  // inside the far cube, outside the near one
    EXPECT_TRUE(Bluish(Pixel(img, c, static_cast<int>(beside.x()), static_cast<int>(beside.y()))))
        << near_first;
  }
}

// The cameras see the robot's own body: its boxes drawn at their poses cover the pixels
// where they project, in the body's colour (a shin box seen from a camera above and in front).
TEST(Renderer, DrawsTheRobotsBodies) {
  robot::BodyTree tree;
  robot::Body shin;
  shin.name = "LTibia";
  robot::CollisionShape box;
  box.box_size_m = Eigen::Vector3d(0.06, 0.06, 0.09);
  shin.collisions.push_back(box);
  shin.collision_links.push_back("LTibia");
  tree.bodies.push_back(shin);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.1);
  Scene s;
  AddSplField(s);
  AddRobot(tree, {pose}, s);
  Camera c;
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  cam.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  cam.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();  // pitched down
  c.optical_in_world = OpticalFrame(cam);
  const auto img = Shared().Render(s, c);
  const auto at = *Project(
      c, pose.translation() + Eigen::Vector3d(-0.03, 0, 0));  // the face towards the camera
  const auto p = Pixel(img, c, static_cast<int>(at.x()), static_cast<int>(at.y()));
  EXPECT_GT(p[0], 90);  // grey, not green carpet
  EXPECT_NEAR(p[0], p[1], 20);
  EXPECT_NEAR(p[1], p[2], 20);
  const auto beside = *Project(c, Eigen::Vector3d(0.5, 0.3, 0.0));
  const auto carpet = Pixel(img, c, static_cast<int>(beside.x()), static_cast<int>(beside.y()));
  EXPECT_GT(carpet[1], carpet[0] + 30);  // green
}

TEST(Renderer, RefusesBadSizes) {
  Camera c = LookingAlongX();
  c.width = 0;
  EXPECT_THROW(Shared().Render(Scene{}, c), Error);
}

// A PNG starts with its signature and holds the image's size in its header.
TEST(Png, EncodesAnRgbImage) {
  std::vector<std::uint8_t> rgb(4 * 3 * 3, 200);
  const auto png = EncodePng(rgb, 4, 3);
  ASSERT_GT(png.size(), 24u);
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, png.begin()));
  EXPECT_EQ(png[19], 4);  // IHDR width, big endian, low byte
  EXPECT_EQ(png[23], 3);  // height
  EXPECT_THROW(EncodePng(rgb, 5, 3), Error);
}

}  // namespace
}  // namespace evogait::render
