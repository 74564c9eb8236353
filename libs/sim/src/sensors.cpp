#include "evogait/sim/sensors.h"

#include <algorithm>
#include <cmath>

namespace evogait::sim {
namespace {

Eigen::Vector3d Vec(const std::vector<double>& v) {
  return v.size() == 3 ? Eigen::Vector3d(v[0], v[1], v[2]) : Eigen::Vector3d::Zero();
}

}  // namespace

std::uint64_t SensorSeed(std::uint64_t trial_seed) {
  std::uint64_t z = trial_seed + 0x53454e534f52ULL * 0x9e3779b97f4a7c15ULL;  // SplitMix64 of its own stream
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Imu::Imu(const SensorOptions& options, std::uint64_t seed, double tick_s, const Eigen::Vector3d& gravity_world_mps2)
    : options_(options),
      tick_s_(tick_s),
      gravity_(gravity_world_mps2),
      delay_ticks_(static_cast<std::size_t>(std::llround(options.imu_delay_s / tick_s))),
      rng_(seed) {}

ImuSample Imu::Read(const Eigen::Isometry3d& torso) {
  const Eigen::Matrix3d r = torso.linear();
  const Eigen::Vector3d p = torso * kAccelerometerInTorsoM;
  if (!started_) {
    started_ = true;
    last_rotation_ = r;
    last_position_ = p;
    last_velocity_.setZero();
  }
  const Eigen::AngleAxisd turn(last_rotation_.transpose() * r);  // in the previous torso frame
  const Eigen::Vector3d w_world = last_rotation_ * (turn.axis() * turn.angle() / tick_s_);
  const Eigen::Vector3d v = (p - last_position_) / tick_s_;
  const Eigen::Vector3d a = (v - last_velocity_) / tick_s_;
  last_rotation_ = r;
  last_position_ = p;
  last_velocity_ = v;

  ImuSample s;
  s.gyro_rad_per_s = r.transpose() * w_world + Vec(options_.gyro_bias_rad_per_s);
  s.accel_mps2 = r.transpose() * (a - gravity_) + Vec(options_.accel_bias_mps2);
  for (int i = 0; i < 3; ++i) {
    s.gyro_rad_per_s[i] += options_.gyro_noise_rad_per_s * normal_(rng_);
    s.accel_mps2[i] += options_.accel_noise_mps2 * normal_(rng_);
  }
  pending_.push_back(s);
  while (pending_.size() > delay_ticks_ + 1) pending_.pop_front();
  return pending_.front();
}

FsrReading ReadFsr(const std::array<std::vector<Engine::ContactPoint>, 2>& contacts,
                   const std::array<Eigen::Isometry3d, 2>& feet, double noise_n, std::mt19937_64& rng) {
  FsrReading out;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t k = 0; k < 2; ++k) {
    // The rectangle the sensors span (front x, rear x, left y, right y), in this foot's frame.
    const double front = kLeftFsrXyM[0][0], rear = 0.5 * (kLeftFsrXyM[2][0] + kLeftFsrXyM[3][0]);
    const double left = k == 0 ? kLeftFsrXyM[0][1] : -kLeftFsrXyM[1][1];
    const double right = k == 0 ? kLeftFsrXyM[1][1] : -kLeftFsrXyM[0][1];
    std::array<double, 4>& n = k == 0 ? out.left_n : out.right_n;
    for (const auto& c : contacts[k]) {
      const Eigen::Vector3d p = feet[k].inverse() * c.point_m;
      const double u = std::clamp((p.x() - rear) / (front - rear), 0.0, 1.0);   // 1 at the front
      const double v = std::clamp((p.y() - right) / (left - right), 0.0, 1.0);  // 1 on the left side
      n[0] += c.normal_force_n * u * v;                  // FL
      n[1] += c.normal_force_n * u * (1.0 - v);          // FR
      n[2] += c.normal_force_n * (1.0 - u) * v;          // RL
      n[3] += c.normal_force_n * (1.0 - u) * (1.0 - v);  // RR
    }
    for (double& f : n) f = std::clamp(f + noise_n * normal(rng), 0.0, kFsrMaxN);
  }
  return out;
}

}  // namespace evogait::sim
