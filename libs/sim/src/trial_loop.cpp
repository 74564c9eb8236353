#include "evogait/sim/trial_loop.h"

#include <cmath>
#include <numbers>
#include <random>

#include "evogait/gait/controller.h"
#include "evogait/sim/engine.h"
#include "evogait/sim/fitness.h"
#include "evogait/sim/sensors.h"

namespace evogait::sim {
namespace {

long long StepsFor(double seconds, double step_s) {
  return static_cast<long long>(std::llround(seconds / step_s));
}

void Record(const Engine& world, const gait::LegTargets& commanded, Trajectory& out) {
  const Eigen::Isometry3d t = world.TorsoPose();
  const Eigen::Quaterniond q(t.linear());
  TrajectoryFrame f{};
  f.t_s = world.time_s();
  for (int i = 0; i < 3; ++i) f.position_m[i] = t.translation()[i];
  f.orientation_wxyz[0] = q.w();
  f.orientation_wxyz[1] = q.x();
  f.orientation_wxyz[2] = q.y();
  f.orientation_wxyz[3] = q.z();
  f.joint_angles_rad = world.JointAngles();
  f.target_rad = commanded;
  out.frames.push_back(f);
}

}  // namespace

TrialResult RunTrial(Engine& world, const gait::Genome& genome, const TrialOptions& options, Trajectory* record) {
  Validate(options);
  gait::Validate(genome);
  const double dt = options.physics.time_step_s;
  const long long steps_per_tick =
      std::max(1LL, StepsFor(1.0 / options.servo.control_rate_hz, dt));
  const long long steps_per_frame = std::max(1LL, StepsFor(1.0 / options.record_rate_hz, dt));
  const double tick_s = static_cast<double>(steps_per_tick) * dt;

  gait::LegTargets neutral = gait::NeutralPosture();
  if (options.start_noise_deg > 0.0) {
    std::mt19937_64 rng(options.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double& q : neutral) q += u(rng) * options.start_noise_deg * std::numbers::pi / 180.0;
  }
  world.Place(neutral);
  gait::LegTargets commanded = neutral;  // what the servos were last told to hold
  if (record) {
    record->rate_hz = 1.0 / (static_cast<double>(steps_per_frame) * dt);
    record->frames.clear();
    Record(world, commanded, *record);
  }

  TrialResult result;
  const FallLimits limits{options.fall_torso_height_m,
                          options.fall_tilt_deg * std::numbers::pi / 180.0};
  long long step = 0;
  EnergyAccumulator energy;
  bool in_gait = false;
  auto advance = [&] {
    world.Step();
    ++step;
    if (in_gait) {
      const gait::LegTargets tau = world.MotorTorques();
      const gait::LegTargets w = world.JointSpeeds();
      energy.Add(tau.data(), w.data(), tau.size(), dt);
    }
    if (record && step % steps_per_frame == 0) Record(world, commanded, *record);
  };

  // 1. Settle.
  const long long settle_steps = StepsFor(options.settle_s, dt);
  for (long long i = 0; i < settle_steps; ++i) advance();
  const TorsoSample after_settle = world.Torso(0.0);
  if (after_settle.z_m < limits.min_torso_height_m || after_settle.tilt_rad > limits.max_tilt_rad) {
    result.fell_during_settle = true;
  }
  if (record) record->gait_start_s = world.time_s();

  // 2. Gait.
  gait::GaitController controller(genome, options.blend_s);
  Imu imu(options.sensors, SensorSeed(options.seed), tick_s, GravityVector(options.physics));
  IndicatorAccumulator acc(limits);
  acc.Add(after_settle);
  ArtefactAccumulator artefacts;
  auto sample_soles = [&](double t, const std::array<Engine::SoleState, 2>& soles) {
    SoleSample s[2];
    for (int k = 0; k < 2; ++k) {
      for (std::size_t c = 0; c < 4; ++c) {
        s[k].x_m[c] = soles[static_cast<std::size_t>(k)].corners_m[c].x();
        s[k].y_m[c] = soles[static_cast<std::size_t>(k)].corners_m[c].y();
        s[k].z_m[c] = soles[static_cast<std::size_t>(k)].corners_m[c].z();
      }
    }
    artefacts.Add(t, s[0], s[1]);
  };
  sample_soles(0.0, world.Soles());
  CopAccumulator cop(world.TotalMassKg() * options.physics.gravity_mps2);
  auto sample_cop = [&](const std::array<Engine::SoleState, 2>& soles) {
    const auto contacts = world.SoleContacts();
    CopSample c;
    for (std::size_t k = 0; k < 2; ++k) {
      if (contacts[k].empty()) continue;
      for (const auto& p : contacts[k]) {
        c.points_xy_m.push_back({p.point_m.x(), p.point_m.y()});
        c.normal_forces_n.push_back(p.normal_force_n);
      }
      for (const auto& corner : soles[k].corners_m) c.support_xy_m.push_back({corner.x(), corner.y()});
    }
    cop.Add(c);
  };
  in_gait = true;
  const auto& push = options.physics;
  const long long ticks = std::max(1LL, StepsFor(options.duration_s, tick_s));
  for (long long k = 0; k < ticks && !acc.fallen(); ++k) {
    const double t_gait = static_cast<double>(k) * tick_s;
    gait::GyroReading gyro;
    if (controller.closed_loop()) {  // an open-loop gait reads nothing
      const ImuSample r = imu.Read(world.TorsoPose());
      for (int i = 0; i < 3; ++i) gyro.rate_rad_per_s[static_cast<std::size_t>(i)] = r.gyro_rad_per_s[i];
    }
    commanded = controller.Targets(t_gait, k == 0 ? 0.0 : tick_s, gyro);
    world.SetTargets(commanded);
    // A push is an impulse spread over the one control tick that contains push_time_s.
    const bool pushing = push.push_impulse_n_s > 0.0 && push.push_time_s >= t_gait && push.push_time_s < t_gait + tick_s;
    const double f = pushing ? push.push_impulse_n_s / tick_s : 0.0;
    world.SetTorsoForce(f * std::cos(push.push_direction_rad), f * std::sin(push.push_direction_rad));
    for (long long s = 0; s < steps_per_tick; ++s) advance();
    acc.Add(world.Torso(static_cast<double>(k + 1) * tick_s));
    const auto soles = world.Soles();  // once per tick, for the artefacts and the centre of pressure
    sample_soles(static_cast<double>(k + 1) * tick_s, soles);
    sample_cop(soles);
  }

  result.indicators = acc.Finish();
  artefacts.Finish(result.indicators);
  cop.Finish(result.indicators);
  energy.Finish(result.indicators, world.TotalMassKg(), options.physics.gravity_mps2);
  result.fitness = Fitness(result.indicators, options.fitness, options.duration_s);
  result.sim_time_s = world.time_s();
  result.physics_steps = step;
  return result;
}

}  // namespace evogait::sim
