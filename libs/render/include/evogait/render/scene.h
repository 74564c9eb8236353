// What the live robot's cameras see, as plain geometry (pure, no OpenGL): the robot's collision
// boxes at its body poses, an SPL-style field (green carpet, white lines) and a ball; and the
// pinhole camera that looks at it, with the intrinsics a sensor_msgs/CameraInfo carries.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "evogait/robot/body_tree.h"

namespace evogait::render {

struct Box {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and orientation, world
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();        // full edge lengths
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones();           // 0..1
};

struct Sphere {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double radius_m = 0.05;
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones();
};

struct Scene {
  std::vector<Box> boxes;
  std::vector<Sphere> spheres;
  Eigen::Vector3f sky_rgb{0.55f, 0.62f, 0.70f};
};

// Every collision shape of every body of `tree` at `body_poses` (world, index = body): boxes
// as they are, spheres and cylinders as their bounding boxes. Feet are darker than the rest.
void AddRobot(const robot::BodyTree& tree, const std::vector<Eigen::Isometry3d>& body_poses,
              Scene& scene);
// The carpet (a 12 x 9 m green slab whose top is z = 0) and the white lines of a 9 x 6 m SPL
// field centred on the origin: border, halfway line, centre circle (0.75 m radius), penalty
// areas (0.6 x 2.2 m) and marks, 5 cm wide.
void AddSplField(Scene& scene);
// The ball, 10 cm across, resting on the carpet at (x, y).
void AddBall(double x_m, double y_m, Scene& scene);

// A pinhole camera. The optical frame follows ROS (REP-103): z forward, x right, y down.
struct Camera {
  Eigen::Isometry3d optical_in_world = Eigen::Isometry3d::Identity();
  double horizontal_fov_rad = 1.0641;  // the Nao V4/V5's 60.97 deg
  int width = 320, height = 240;
  double near_m = 0.02, far_m = 40.0;
};
// The optical frame of a camera body frame (x forward, y left, z up).
Eigen::Isometry3d OpticalFrame(const Eigen::Isometry3d& camera_frame_in_world);

struct Intrinsics {
  double fx, fy, cx, cy;  // pixels; fx = (W/2) / tan(hfov/2), square pixels
};
Intrinsics IntrinsicsOf(const Camera& camera);
// Where a world point projects (pixel column, row from the top-left); nullopt behind the camera.
std::optional<Eigen::Vector2d> Project(const Camera& camera, const Eigen::Vector3d& world_m);

}  // namespace evogait::render
