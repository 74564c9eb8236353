#include "evogait/sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evogait::sim {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

SensorOptions Exact() {
  SensorOptions o;
  o.imu_delay_s = 0.0;
  o.gyro_noise_rad_per_s = 0.0;
  o.accel_noise_mps2 = 0.0;
  return o;
}

Eigen::Isometry3d Yawed(double yaw_rad, const Eigen::Vector3d& at = Eigen::Vector3d(0, 0, 0.3)) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = at;
  return t;
}

}  // namespace

// At rest the accelerometer reads gravity's reaction, +9.81 up, and the gyrometer nothing; a
// torso tilted by 90 degrees about x reads it on its y axis.
TEST(Imu, AtRestReadsGravityUp) {
  Imu imu(Exact(), 1, 0.01, kGravity);
  for (int k = 0; k < 3; ++k) {
    const ImuSample s = imu.Read(Yawed(0.0));
    EXPECT_NEAR(s.accel_mps2.z(), 9.81, 1e-9);
    EXPECT_NEAR(s.accel_mps2.head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(s.gyro_rad_per_s.norm(), 0.0, 1e-12);
  }
  Imu tilted(Exact(), 1, 0.01, kGravity);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(std::acos(0.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ImuSample s = tilted.Read(t);
  EXPECT_NEAR(s.accel_mps2.y(), 9.81, 1e-9);  // the world's up is the tilted torso's +y
}

// A torso turning at a constant yaw rate reads that rate on z; the lever arm of the
// accelerometer, off the turning axis, reads the centripetal acceleration omega^2 r.
TEST(Imu, ATurnReadsItsRateAndTheCentripetalAcceleration) {
  Imu imu(Exact(), 1, 0.01, kGravity);
  const double w = 0.8;
  ImuSample s;
  for (int k = 0; k < 50; ++k) s = imu.Read(Yawed(w * 0.01 * k));
  EXPECT_NEAR(s.gyro_rad_per_s.z(), w, 1e-9);
  EXPECT_NEAR(s.gyro_rad_per_s.head<2>().norm(), 0.0, 1e-9);
  const double r = kAccelerometerInTorsoM.head<2>().norm();
  EXPECT_NEAR(s.accel_mps2.head<2>().norm(), w * w * r, 0.02 * w * w * r);  // finite differences over 10 ms
  // Pointing from the accelerometer to the axis, in the torso frame.
  EXPECT_LT(s.accel_mps2.head<2>().normalized().dot(kAccelerometerInTorsoM.head<2>().normalized()), -0.99);
}

// The bias is added to every reading; the delay hands on the reading of round(delay / dt)
// ticks before (the first until there is one that old).
TEST(Imu, BiasAndDelay) {
  SensorOptions o = Exact();
  o.gyro_bias_rad_per_s = {0.01, -0.02, 0.03};
  o.imu_delay_s = 0.02;
  Imu imu(o, 1, 0.01, kGravity);
  std::vector<double> yaw_rate;
  for (int k = 0; k < 6; ++k) {
    const double yaw = k < 3 ? 0.0 : 0.5 * 0.01 * (k - 2);  // turning from tick 3 on
    const ImuSample s = imu.Read(Yawed(yaw));
    EXPECT_NEAR(s.gyro_rad_per_s.x(), 0.01, 1e-12);
    EXPECT_NEAR(s.gyro_rad_per_s.y(), -0.02, 1e-12);
    yaw_rate.push_back(s.gyro_rad_per_s.z() - 0.03);
  }
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(yaw_rate[static_cast<std::size_t>(k)], 0.0, 1e-12) << k;
  EXPECT_NEAR(yaw_rate[5], 0.5, 1e-9);  // the turn began at tick 3, two ticks before
}

// The noise has the configured spread, and the same seed gives the same readings.
TEST(Imu, NoiseIsSeeded) {
  SensorOptions o = Exact();
  o.gyro_noise_rad_per_s = 0.01;
  Imu a(o, 7, 0.01, kGravity), b(o, 7, 0.01, kGravity), c(o, 8, 0.01, kGravity);
  double sum2 = 0.0;
  bool differs = false;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const ImuSample sa = a.Read(Yawed(0.0)), sb = b.Read(Yawed(0.0)), sc = c.Read(Yawed(0.0));
    EXPECT_EQ(sa.gyro_rad_per_s, sb.gyro_rad_per_s);
    differs = differs || sa.gyro_rad_per_s != sc.gyro_rad_per_s;
    sum2 += sa.gyro_rad_per_s.squaredNorm();
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(std::sqrt(sum2 / (3.0 * n)), 0.01, 0.001);
  EXPECT_NE(SensorSeed(7), 7u);
}

// A force at a sensor loads that sensor alone; one at the centre of the sensors' rectangle is
// shared in four; the right foot's sensors are the left's mirrored; each reads at most 25 N;
// the reading is in the foot's frame wherever the foot stands.
TEST(Fsr, ForcesAreSharedByPositionAndSaturate) {
  std::mt19937_64 rng(1);
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = Eigen::Isometry3d::Identity();
  left.translation() = Eigen::Vector3d(1.0, 0.05, 0.045);
  left.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  right.translation() = Eigen::Vector3d(1.0, -0.05, 0.045);
  const auto at = [](const Eigen::Isometry3d& foot, double x, double y) { return foot * Eigen::Vector3d(x, y, -0.045); };
  std::array<std::vector<Engine::ContactPoint>, 2> contacts;
  contacts[0].push_back({at(left, 0.07025, 0.0299), 10.0});  // on FL
  const double cx = 0.5 * (0.07025 - 0.02995), cy = 0.5 * (0.0299 - 0.0231);
  contacts[1].push_back({at(right, cx, -cy), 8.0});           // the centre of the right foot's rectangle
  FsrReading r = ReadFsr(contacts, {left, right}, 0.0, rng);
  EXPECT_NEAR(r.left_n[0], 10.0, 1e-9);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(r.left_n[static_cast<std::size_t>(k)], 0.0, 1e-9);
  for (double f : r.right_n) EXPECT_NEAR(f, 2.0, 1e-9);
  contacts[0] = {{at(left, 0.2, 0.0299), 40.0}};  // beyond the toes: the front edge, saturated
  r = ReadFsr(contacts, {left, right}, 0.0, rng);
  EXPECT_EQ(r.left_n[0], kFsrMaxN);
  EXPECT_NEAR(r.left_n[2], 0.0, 1e-9);
  // Noise never reads below 0.
  r = ReadFsr({}, {left, right}, 1.0, rng);
  for (double f : r.left_n) EXPECT_GE(f, 0.0);
}

}  // namespace evogait::sim
