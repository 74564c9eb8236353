// evogait-robot: one live simulated Nao on the DDS domain, in ROS 2's wire conventions
// (idl/ros2.idl, docs/robot.md). A thin shell around live::LiveRobot:
//  - DDS listeners queue the commands; the stepping thread applies them at the start of the next
//    control period and publishes a refusal on /nao/status for a bad one (the robot keeps its
//    last valid command);
//  - every control period it publishes /clock, /joint_states, /nao/pose, /imu, /nao/fsr and /tf;
//  - every camera period (10 Hz of simulated time) it hands the body poses to the camera thread,
//    which renders both head cameras and publishes them. A frame still being rendered when the
//    next is due is dropped: rendering never holds the physics back.
// Pacing: real time (optionally K times), or lockstep, where it advances only the number of
// control periods a client asks for on /nao/lockstep/step.
#pragma once

#include <cstdint>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>

#include "evogait/live/live_robot.h"
#include "evogait/render/scene.h"

namespace evogait::robot_service {

namespace topics {
inline constexpr const char* kClock = "/clock";
inline constexpr const char* kJointStates = "/joint_states";
inline constexpr const char* kPose = "/nao/pose";
inline constexpr const char* kTf = "/tf";
inline constexpr const char* kImu = "/imu";
inline constexpr const char* kFsr = "/nao/fsr";
inline constexpr const char* kTopImage = "/nao/camera/top/image_raw";
inline constexpr const char* kTopInfo = "/nao/camera/top/camera_info";
inline constexpr const char* kBottomImage = "/nao/camera/bottom/image_raw";
inline constexpr const char* kBottomInfo = "/nao/camera/bottom/camera_info";
inline constexpr const char* kStatus = "/nao/status";
inline constexpr const char* kJointCommands = "/joint_commands";
inline constexpr const char* kHeadCommand = "/nao/head/command";
inline constexpr const char* kGaitCommand = "/nao/gait/command";
inline constexpr const char* kReset = "/nao/reset";
inline constexpr const char* kLockstepStep = "/nao/lockstep/step";
}  // namespace topics

struct RobotConfig {
  live::LiveOptions live;
  double speed = 1.0;     // times real time (ignored in lockstep)
  bool lockstep = false;  // advance only when asked on /nao/lockstep/step
  int domain_id = 0;      // ROS_DOMAIN_ID
  bool cameras = true;    // render and publish the two head cameras
  double camera_rate_hz = 10.0;
  int image_width = 320, image_height = 240;
  std::array<double, 2> ball_xy_m{1.0, 0.0};  // where the ball lies on the field
};
// Throws Error(kInvalidArgument) naming the bad field.
void Validate(const RobotConfig& config);

// The head cameras of `model`: the body they are fixed to and their frames in it (URDF links
// CameraTop_frame, CameraBottom_frame). Throws Error(kInvalidArgument) without a Head link.
struct HeadCameras {
  int head_body = -1;
  Eigen::Isometry3d top_in_head, bottom_in_head;
};
HeadCameras FindHeadCameras(const sim::SimModel& model);
// What the cameras see at these body poses: the field, the ball and the robot.
render::Scene LiveScene(const sim::SimModel& model,
                        const std::vector<Eigen::Isometry3d>& body_poses,
                        const RobotConfig& config);
// One camera at `in_head` on a head at `head_pose`, with the configured image size.
render::Camera CameraAt(const RobotConfig& config, const Eigen::Isometry3d& head_pose,
                        const Eigen::Isometry3d& in_head);

class RobotApp {
 public:
  RobotApp(RobotConfig config, std::shared_ptr<const sim::SimModel> whole_body_model);
  ~RobotApp();
  void Run();   // blocks until Stop()
  void Stop();  // callable from a signal handler

 private:
  struct Dds;
  struct Cameras;
  using Command = std::function<void(live::LiveRobot&)>;
  void Enqueue(std::string topic, Command c);
  void ApplyCommands();
  // Publishes the state; a new tick also offers a camera frame when one is due.
  void Publish(bool new_tick = true);
  void Refuse(const std::string& topic, const std::string& why);

  RobotConfig config_;
  std::shared_ptr<const sim::SimModel> model_;
  live::LiveRobot robot_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<Cameras> cameras_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, Command>> commands_;
  struct FixedLink {
    std::string body, link;
    Eigen::Isometry3d in_body;
  };
  std::vector<FixedLink> fixed_links_;  // published on /tf with every tick
  // One request, and all those not yet run together, may ask for at most this many control
  // periods (10 min at 100 Hz): a count such as 2^32 - 1 would hold the robot for months of
  // simulated time with no way to stop it but a reset of the process.
  static constexpr std::uint32_t kMaxLockstepSteps = 60000;
  long long steps_granted_ = 0;         // lockstep: control periods asked for and not yet run
  std::atomic<bool> stop_{false};
};

}  // namespace evogait::robot_service
