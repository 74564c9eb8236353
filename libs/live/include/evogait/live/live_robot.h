// A live simulated Nao, whole body, stepped in simulated time: the core of evogait-robot
// (services/robot), with no I/O. It holds one engine (engine.h) with every revolute joint
// actuated (SimModel Scope::kWholeBody) and the controller between commands and servo targets:
//
//  - SetAngles: position goals by joint name, reached at a fraction of each joint's maximum
//    speed, as NAOqi's ALMotion.setAngles does: the target moves towards the goal by at most
//    fraction * velocity limit * control period per tick. RHipYawPitch follows LHipYawPitch
//    (one motor drives both on the Nao); a command naming only RHipYawPitch drives both.
//  - CommandHead: HeadYaw and HeadPitch in position mode (full speed) or velocity mode (rad/s,
//    held until the next head command, stopping at the joint limits).
//  - StartGait / StopGait: the gait controller on the legs (gait/controller.h: the paper's CPG,
//    or the CPG with feedback reading the inertial unit), blending in from the neutral posture
//    over blend_s as a trial does; stopping returns the legs to the neutral posture.
//  - Reset: a fresh engine with the robot standing in the neutral posture at the origin.
//
// A refused command throws Error(kInvalidArgument) with the reason and changes nothing.
// Tick() advances one control period: controller -> targets -> physics steps. The same commands
// at the same ticks give bit-identical states.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evogait/gait/controller.h"
#include "evogait/gait/cpg.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/engine.h"
#include "evogait/sim/options.h"
#include "evogait/sim/sensors.h"
#include "evogait/sim/sim_model.h"

namespace evogait::live {

struct LiveOptions {
  sim::EngineKind engine = sim::EngineKind::kBullet;
  sim::PhysicsOptions physics;
  sim::ServoOptions servo;  // servo.control_rate_hz is the control rate (100 Hz by default)
  double blend_s = 1.0;     // a gait blends in from the neutral posture over this gait time
  sim::SensorOptions sensors;  // the inertial unit (sim/sensors.h), read every tick
  std::uint64_t seed = 0;      // its noise's stream (sim::SensorSeed)
};
// Throws Error(kInvalidArgument) naming the bad field.
void Validate(const LiveOptions& options);

enum class HeadMode { kPosition, kVelocity };
// The mode of a head command as messages carry it (idl/ros2.idl HeadCommand): 0 position,
// 1 velocity. Throws Error(kInvalidArgument) for any other code.
HeadMode HeadModeFromCode(unsigned code);

struct JointStates {
  std::vector<std::string> names;  // URDF names, every actuated joint
  std::vector<double> position_rad, velocity_rad_per_s, effort_n_m;
};

// What the IMU in the torso measures, in the torso frame (x forward, y left, z up): the
// inertial unit of sim/sensors.h (noise, bias and delay as the options say) and the torso's
// orientation (the Nao's inertial board computes its angles itself).
struct ImuReading {
  Eigen::Quaterniond orientation;              // torso in the world
  Eigen::Vector3d angular_velocity_rad_per_s;  // torso frame
  Eigen::Vector3d linear_acceleration_mps2;    // specific force, torso frame (+g up at rest)
};

class LiveRobot {
 public:
  // `model` must have Scope::kWholeBody. Throws Error for bad options.
  LiveRobot(std::shared_ptr<const sim::SimModel> model, const LiveOptions& options);

  void SetAngles(const std::vector<std::string>& names, const std::vector<double>& angles_rad,
                 double fraction_max_speed);
  void CommandHead(HeadMode mode, double yaw, double pitch);
  void StartGait(const gait::Genome& genome);
  void StopGait();
  void Reset();

  void Tick();

  // Simulated time since the start (s); Reset does not rewind it.
  double time_s() const { return static_cast<double>(ticks_) * period_s_; }
  long long ticks() const { return ticks_; }
  double control_period_s() const { return period_s_; }
  bool walking() const { return gait_.has_value(); }

  JointStates Joints() const;
  Eigen::Isometry3d TorsoPose() const { return engine_->TorsoPose(); }
  // World pose of each body of model().tree() (index = body).
  std::vector<Eigen::Isometry3d> BodyPoses() const { return engine_->BodyPoses(); }
  ImuReading Imu() const;
  // The foot pressure sensors after the last tick (sim/sensors.h).
  const sim::FsrReading& Fsr() const { return fsr_; }
  const sim::SimModel& model() const { return *model_; }
  // The servo target of each body's joint now (index = body), after the last tick.
  const std::vector<double>& targets_rad() const { return target_; }

 private:
  int Body(const std::string& joint) const;
  void Place();

  std::shared_ptr<const sim::SimModel> model_;
  LiveOptions options_;
  double period_s_ = 0.01;
  long long steps_per_tick_ = 1;
  std::unique_ptr<sim::Engine> engine_;
  long long ticks_ = 0;
  std::vector<double> goal_, target_, rate_rad_per_s_;  // index = body
  int head_yaw_ = -1, head_pitch_ = -1, l_hip_yaw_ = -1, r_hip_yaw_ = -1;
  std::optional<std::array<double, 2>> head_velocity_;  // yaw, pitch (rad/s)
  struct Gait {
    gait::GaitController controller;
    long long start_tick;
  };
  std::optional<Gait> gait_;
  std::optional<sim::Imu> imu_;
  sim::ImuSample reading_;  // the inertial unit's reading after the last tick
  std::mt19937_64 fsr_rng_;
  sim::FsrReading fsr_;
  void ReadSensors();
};

}  // namespace evogait::live
