// The Nao's inertial unit as a feedback gait reads it (pure: the caller gives the torso's pose
// at each control tick). The gyrometer and the accelerometer sit at their frames in the torso
// (Aldebaran's, as in the URDF of nao-h25-facts.md §1: accelerometer (-0.008, 0.00606, 0.027) m,
// gyrometer (-0.008, 0.006, 0.029) m, both aligned with the torso frame).
//
// At every tick k (period dt) with the torso pose T_k:
//   gyro_k  = R_k^T w_k + b_g + n_g            w_k the torso's angular velocity, world frame, from
//                                              the relative rotation R_{k-1}^T R_k over dt
//   accel_k = R_k^T (a_k - g) + b_a + n_a      a_k the accelerometer point's acceleration, the
//                                              second difference of its world position over dt;
//                                              g the gravity vector (so +9.81 on z at rest)
// with n ~ N(0, sigma^2) per axis from a stream seeded by the trial, and b the options' biases.
// The reading returned at tick k is the one of tick k - round(delay / dt) (the first reading
// until there is one that old): the time the inertial board and the DCM take to hand it on.
// Differences use the previous tick, so the first reading of a trial is at rest.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <array>
#include <deque>
#include <random>

#include "evogait/sim/engine.h"
#include "evogait/sim/options.h"

namespace evogait::sim {

inline const Eigen::Vector3d kAccelerometerInTorsoM{-0.008, 0.00606, 0.027};
inline const Eigen::Vector3d kGyrometerInTorsoM{-0.008, 0.006, 0.029};

struct ImuSample {
  Eigen::Vector3d gyro_rad_per_s = Eigen::Vector3d::Zero();  // torso frame: x roll, y pitch, z yaw
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();      // specific force, torso frame
};

class Imu {
 public:
  // gravity_world_mps2: the world's gravity vector (a slope tilts it).
  Imu(const SensorOptions& options, std::uint64_t seed, double tick_s, const Eigen::Vector3d& gravity_world_mps2);
  // The reading handed on at this tick, for the torso's pose now.
  ImuSample Read(const Eigen::Isometry3d& torso);

 private:
  SensorOptions options_;
  double tick_s_;
  Eigen::Vector3d gravity_;
  std::size_t delay_ticks_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool started_ = false;
  Eigen::Matrix3d last_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
  std::deque<ImuSample> pending_;
};

// The Nao's foot pressure sensors: four force-sensitive resistors under each sole, at their
// positions in the foot's frame (nao-h25-facts §4a; left foot, x forward, y left):
//   FL (0.07025, 0.0299), FR (0.07025, -0.0231), RL (-0.03025, 0.0299), RR (-0.02965, -0.0191),
// the right foot's mirrored in y. Each contact's normal force is shared among a foot's four
// sensors by bilinear weights over the rectangle they span (the point clamped into it; a force
// outside the rectangle loads its nearest edge); each sensor then reads its share plus Gaussian
// noise, clipped to its range of 0-25 N.
inline constexpr double kFsrMaxN = 25.0;
// Left foot, in the order FL, FR, RL, RR (m).
inline constexpr std::array<std::array<double, 2>, 4> kLeftFsrXyM = {
    {{0.07025, 0.0299}, {0.07025, -0.0231}, {-0.03025, 0.0299}, {-0.02965, -0.0191}}};
struct FsrReading {
  std::array<double, 4> left_n{}, right_n{};  // FL, FR, RL, RR
};
// contacts: each foot's (left, right) from Engine::SoleContacts; feet: each foot body's world pose.
FsrReading ReadFsr(const std::array<std::vector<Engine::ContactPoint>, 2>& contacts,
                   const std::array<Eigen::Isometry3d, 2>& feet, double noise_n, std::mt19937_64& rng);

// The seed of a trial's sensor noise: its own stream of the trial seed, so the other draws of
// the trial are the same with and without sensors.
std::uint64_t SensorSeed(std::uint64_t trial_seed);

}  // namespace evogait::sim
