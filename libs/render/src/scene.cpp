#include "evogait/render/scene.h"

#include <cmath>
#include <numbers>

namespace evogait::render {
namespace {

const Eigen::Vector3f kWhite{0.95f, 0.95f, 0.95f};
const Eigen::Vector3f kBody{0.86f, 0.86f, 0.84f};
const Eigen::Vector3f kFoot{0.35f, 0.36f, 0.40f};
const Eigen::Vector3f kCarpet{0.13f, 0.52f, 0.18f};
const Eigen::Vector3f kBall{0.98f, 0.42f, 0.05f};
constexpr double kLineWidthM = 0.05;
constexpr double kLineThicknessM = 0.002;

// A white line segment from a to b on the carpet.
void Line(Eigen::Vector2d a, Eigen::Vector2d b, Scene& s) {
  const Eigen::Vector2d d = b - a;
  Box box;
  box.pose.translation() =
      Eigen::Vector3d((a.x() + b.x()) / 2, (a.y() + b.y()) / 2, kLineThicknessM / 2);
  box.pose.linear() =
      Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  box.size_m = Eigen::Vector3d(d.norm() + kLineWidthM, kLineWidthM, kLineThicknessM);
  box.rgb = kWhite;
  s.boxes.push_back(box);
}

}  // namespace

void AddRobot(const robot::BodyTree& tree, const std::vector<Eigen::Isometry3d>& body_poses,
              Scene& scene) {
  for (std::size_t b = 0; b < tree.bodies.size() && b < body_poses.size(); ++b) {
    const auto& body = tree.bodies[b];
    for (std::size_t k = 0; k < body.collisions.size(); ++k) {
      const auto& c = body.collisions[k];
      Box box;
      box.pose = body_poses[b] * c.pose;
      switch (c.type) {
        case robot::ShapeType::kBox:
          box.size_m = c.box_size_m;
          break;
        case robot::ShapeType::kSphere:
          box.size_m = Eigen::Vector3d::Constant(2 * c.radius_m);
          break;
        case robot::ShapeType::kCylinder:
          box.size_m = Eigen::Vector3d(2 * c.radius_m, 2 * c.radius_m, c.length_m);
          break;
      }
      const std::string& link = body.collision_links[k];
      box.rgb = (link == "l_ankle" || link == "r_ankle") ? kFoot : kBody;
      scene.boxes.push_back(box);
    }
  }
}

void AddSplField(Scene& s) {
  Box carpet;
  carpet.pose.translation() = Eigen::Vector3d(0, 0, -0.05);
  carpet.size_m = Eigen::Vector3d(12.0, 9.0, 0.1);
  carpet.rgb = kCarpet;
  s.boxes.push_back(carpet);
  const double hx = 4.5, hy = 3.0;
  Line({-hx, -hy}, {hx, -hy}, s);
  Line({-hx, hy}, {hx, hy}, s);
  Line({-hx, -hy}, {-hx, hy}, s);
  Line({hx, -hy}, {hx, hy}, s);
  Line({0, -hy}, {0, hy}, s);
  const int segments = 32;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * std::numbers::pi * i / segments,
                 a1 = 2 * std::numbers::pi * (i + 1) / segments;
    Line({0.75 * std::cos(a0), 0.75 * std::sin(a0)}, {0.75 * std::cos(a1), 0.75 * std::sin(a1)}, s);
  }
  for (double side : {-1.0, 1.0}) {
    const double goal_x = side * hx, box_x = side * (hx - 0.6);
    Line({box_x, -1.1}, {box_x, 1.1}, s);
    Line({goal_x, -1.1}, {box_x, -1.1}, s);
    Line({goal_x, 1.1}, {box_x, 1.1}, s);
    const double mark = side * (hx - 1.3);
    Line({mark - 0.05, 0}, {mark + 0.05, 0}, s);
  }
  Line({-0.05, 0}, {0.05, 0}, s);
}

void AddBall(double x_m, double y_m, Scene& scene) {
  scene.spheres.push_back(Sphere{Eigen::Vector3d(x_m, y_m, 0.05), 0.05, kBall});
}

Eigen::Isometry3d OpticalFrame(const Eigen::Isometry3d& camera_frame_in_world) {
  Eigen::Matrix3d optical_in_camera;
  // Columns: the optical x (right), y (down), z (forward) axes in the camera frame.
  optical_in_camera << 0, 0, 1,  //
      -1, 0, 0,                  //
      0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = optical_in_camera;
  return camera_frame_in_world * t;
}

Intrinsics IntrinsicsOf(const Camera& c) {
  const double f = (c.width / 2.0) / std::tan(c.horizontal_fov_rad / 2.0);
  return {f, f, c.width / 2.0, c.height / 2.0};
}

std::optional<Eigen::Vector2d> Project(const Camera& camera, const Eigen::Vector3d& world_m) {
  const Eigen::Vector3d p = camera.optical_in_world.inverse() * world_m;
  if (p.z() <= 0) return std::nullopt;
  const Intrinsics k = IntrinsicsOf(camera);
  return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

}  // namespace evogait::render
