#include "evogait/live/live_robot.h"
#include "evogait/engines/make_engine.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "evogait/common/error.h"
#include "evogait/sim/servo.h"

namespace evogait::live {
namespace {

std::string Num(double v) {
  std::string s = std::to_string(v);
  return s;
}

}  // namespace

HeadMode HeadModeFromCode(unsigned code) {
  if (code > 1)
    ThrowInvalid("head command: mode " + std::to_string(code) + " is not 0 (position) or 1 (velocity)");
  return code == 0 ? HeadMode::kPosition : HeadMode::kVelocity;
}

void Validate(const LiveOptions& options) {
  // The trial options' rules cover physics and servo; a trial with these settings must be valid.
  sim::TrialOptions t;
  t.engine = options.engine;
  t.physics = options.physics;
  t.servo = options.servo;
  t.blend_s = options.blend_s;
  t.sensors = options.sensors;
  sim::Validate(t);
}

LiveRobot::LiveRobot(std::shared_ptr<const sim::SimModel> model, const LiveOptions& options)
    : model_(std::move(model)), options_(options) {
  if (!model_ || model_->scope() != sim::Scope::kWholeBody)
    ThrowInvalid("live robot: the model must actuate the whole body (Scope::kWholeBody)");
  Validate(options_);
  const double dt = options_.physics.time_step_s;
  steps_per_tick_ = std::max(
      1LL, static_cast<long long>(std::llround(1.0 / options_.servo.control_rate_hz / dt)));
  period_s_ = static_cast<double>(steps_per_tick_) * dt;
  head_yaw_ = model_->BodyOfJoint("HeadYaw");
  head_pitch_ = model_->BodyOfJoint("HeadPitch");
  l_hip_yaw_ = model_->BodyOfJoint("LHipYawPitch");
  r_hip_yaw_ = model_->BodyOfJoint("RHipYawPitch");
  if (head_yaw_ < 0 || head_pitch_ < 0 || l_hip_yaw_ < 0 || r_hip_yaw_ < 0)
    ThrowInvalid("live robot: the model lacks a head or hip yaw-pitch joint");
  Place();
}

void LiveRobot::Place() {
  engine_ = engines::MakeEngine(options_.engine, *model_, options_.physics, options_.servo);
  engine_->Place(gait::NeutralPosture());
  goal_ = model_->Posture(gait::NeutralPosture());
  target_ = goal_;
  rate_rad_per_s_.assign(goal_.size(), 0.0);
  for (std::size_t b = 1; b < goal_.size(); ++b)
    rate_rad_per_s_[b] = model_->limits()[b].velocity_rad_per_s;
  head_velocity_.reset();
  gait_.reset();
  imu_.emplace(options_.sensors, sim::SensorSeed(options_.seed), period_s_, sim::GravityVector(options_.physics));
  fsr_rng_.seed(sim::SensorSeed(options_.seed) ^ 0x465352ULL);  // a stream of its own
  ReadSensors();
}

void LiveRobot::ReadSensors() {
  reading_ = imu_->Read(engine_->TorsoPose());
  const auto poses = engine_->BodyPoses();
  fsr_ = sim::ReadFsr(engine_->SoleContacts(),
                      {poses[static_cast<std::size_t>(model_->left_sole().body)],
                       poses[static_cast<std::size_t>(model_->right_sole().body)]},
                      options_.sensors.fsr_noise_n, fsr_rng_);
}

int LiveRobot::Body(const std::string& joint) const {
  return model_->BodyOfJoint(joint);
}

void LiveRobot::SetAngles(const std::vector<std::string>& names,
                          const std::vector<double>& angles_rad, double fraction_max_speed) {
  if (names.empty()) ThrowInvalid("joint command: no joint named");
  if (names.size() != angles_rad.size())
    ThrowInvalid("joint command: " + std::to_string(names.size()) + " names but " +
                 std::to_string(angles_rad.size()) + " angles");
  if (!(fraction_max_speed > 0.0 && fraction_max_speed <= 1.0))
    ThrowInvalid("joint command: fraction of maximum speed " + Num(fraction_max_speed) +
                 " is not in (0, 1]");
  std::set<std::string> seen;
  std::vector<std::pair<int, double>> goals;
  bool has_left_yaw = false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    const int b = Body(n);
    if (b < 0) ThrowInvalid("joint command: unknown joint \"" + n + "\"");
    if (!seen.insert(n).second) ThrowInvalid("joint command: joint " + n + " named twice");
    const double a = angles_rad[i];
    if (!std::isfinite(a)) ThrowInvalid("joint command: " + n + " angle is not a finite number");
    const auto& lim = model_->limits()[static_cast<std::size_t>(b)];
    if (a < lim.lower_rad || a > lim.upper_rad)
      ThrowInvalid("joint command: " + n + " angle " + Num(a) + " rad is outside its limits [" +
                   Num(lim.lower_rad) + ", " + Num(lim.upper_rad) + "]");
    if (gait_ && model_->leg_side()[static_cast<std::size_t>(b)] != sim::LegSide::kNone)
      ThrowInvalid("joint command: " + n + " is driven by the running gait; stop the gait first");
    if (gait_ && (b == l_hip_yaw_ || b == r_hip_yaw_))
      ThrowInvalid("joint command: " + n + " is held by the running gait; stop the gait first");
    if (b == l_hip_yaw_) has_left_yaw = true;
    goals.emplace_back(b, a);
  }
  for (auto [b, a] : goals) {
    if (b == r_hip_yaw_ && has_left_yaw) continue;  // LHipYawPitch wins, as on the Nao
    const int driven[2] = {b, b == l_hip_yaw_ ? r_hip_yaw_ : (b == r_hip_yaw_ ? l_hip_yaw_ : -1)};
    for (int d : driven) {
      if (d < 0) continue;
      const auto ud = static_cast<std::size_t>(d);
      goal_[ud] = std::clamp(a, model_->limits()[ud].lower_rad, model_->limits()[ud].upper_rad);
      rate_rad_per_s_[ud] = fraction_max_speed * model_->limits()[ud].velocity_rad_per_s;
    }
    if (b == head_yaw_ || b == head_pitch_) head_velocity_.reset();
  }
}

void LiveRobot::CommandHead(HeadMode mode, double yaw, double pitch) {
  if (!std::isfinite(yaw) || !std::isfinite(pitch))
    ThrowInvalid("head command: yaw and pitch must be finite numbers");
  const auto& ly = model_->limits()[static_cast<std::size_t>(head_yaw_)];
  const auto& lp = model_->limits()[static_cast<std::size_t>(head_pitch_)];
  if (mode == HeadMode::kPosition) {
    if (yaw < ly.lower_rad || yaw > ly.upper_rad)
      ThrowInvalid("head command: HeadYaw " + Num(yaw) + " rad is outside its limits [" +
                   Num(ly.lower_rad) + ", " + Num(ly.upper_rad) + "]");
    if (pitch < lp.lower_rad || pitch > lp.upper_rad)
      ThrowInvalid("head command: HeadPitch " + Num(pitch) + " rad is outside its limits [" +
                   Num(lp.lower_rad) + ", " + Num(lp.upper_rad) + "]");
    head_velocity_.reset();
    goal_[static_cast<std::size_t>(head_yaw_)] = yaw;
    goal_[static_cast<std::size_t>(head_pitch_)] = pitch;
    rate_rad_per_s_[static_cast<std::size_t>(head_yaw_)] = ly.velocity_rad_per_s;
    rate_rad_per_s_[static_cast<std::size_t>(head_pitch_)] = lp.velocity_rad_per_s;
    return;
  }
  if (std::abs(yaw) > ly.velocity_rad_per_s)
    ThrowInvalid("head command: HeadYaw speed " + Num(yaw) + " rad/s is above its limit " +
                 Num(ly.velocity_rad_per_s));
  if (std::abs(pitch) > lp.velocity_rad_per_s)
    ThrowInvalid("head command: HeadPitch speed " + Num(pitch) + " rad/s is above its limit " +
                 Num(lp.velocity_rad_per_s));
  head_velocity_ = std::array<double, 2>{yaw, pitch};
}

void LiveRobot::StartGait(const gait::Genome& genome) {
  try {
    gait::Validate(genome);
  } catch (const Error& e) {
    throw Error(e.code(), std::string("gait command: ") + e.what());
  }
  gait_ = Gait{gait::GaitController(genome, options_.blend_s), ticks_};
}

void LiveRobot::StopGait() {
  if (!gait_) return;
  gait_.reset();
  const std::vector<double> neutral = model_->Posture(gait::NeutralPosture());
  for (std::size_t b = 1; b < neutral.size(); ++b) {
    const bool leg = model_->leg_side()[b] != sim::LegSide::kNone ||
                     static_cast<int>(b) == l_hip_yaw_ || static_cast<int>(b) == r_hip_yaw_;
    if (!leg) continue;
    goal_[b] = neutral[b];
    rate_rad_per_s_[b] = model_->limits()[b].velocity_rad_per_s;
  }
}

void LiveRobot::Reset() {
  Place();
}

void LiveRobot::Tick() {
  const double dt = period_s_;
  if (head_velocity_) {
    const int bodies[2] = {head_yaw_, head_pitch_};
    for (int k = 0; k < 2; ++k) {
      const auto b = static_cast<std::size_t>(bodies[k]);
      const auto& lim = model_->limits()[b];
      goal_[b] = std::clamp(target_[b] + (*head_velocity_)[static_cast<std::size_t>(k)] * dt,
                            lim.lower_rad, lim.upper_rad);
      rate_rad_per_s_[b] = lim.velocity_rad_per_s;
    }
  }
  for (std::size_t b = 1; b < target_.size(); ++b) {
    const double step = rate_rad_per_s_[b] * dt;
    target_[b] += std::clamp(goal_[b] - target_[b], -step, step);
  }
  if (gait_) {
    const double t = static_cast<double>(ticks_ - gait_->start_tick) * dt;
    gait::GyroReading gyro;
    for (int i = 0; i < 3; ++i) gyro.rate_rad_per_s[static_cast<std::size_t>(i)] = reading_.gyro_rad_per_s[i];
    const gait::LegTargets legs = gait_->controller.Targets(t, ticks_ == gait_->start_tick ? 0.0 : dt, gyro);
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
      const int b = model_->body_of_leg_joint()[j];
      if (b <= 0) continue;
      const auto ub = static_cast<std::size_t>(b);
      target_[ub] = goal_[ub] =
          std::clamp(legs[j], model_->limits()[ub].lower_rad, model_->limits()[ub].upper_rad);
    }
  }
  engine_->SetBodyTargets(target_);
  for (long long s = 0; s < steps_per_tick_; ++s) engine_->Step();
  ++ticks_;
  ReadSensors();
}

JointStates LiveRobot::Joints() const {
  JointStates out;
  const auto q = engine_->BodyJointAngles();
  const auto w = engine_->BodyJointSpeeds();
  const auto tau = engine_->BodyMotorTorques();
  for (std::size_t b = 1; b < q.size(); ++b) {
    out.names.push_back(model_->joint_names()[b]);
    out.position_rad.push_back(q[b]);
    out.velocity_rad_per_s.push_back(w[b]);
    out.effort_n_m.push_back(tau[b]);
  }
  return out;
}

ImuReading LiveRobot::Imu() const {
  const Eigen::Isometry3d torso = engine_->TorsoPose();
  ImuReading r;
  r.orientation = Eigen::Quaterniond(torso.linear()).normalized();
  r.angular_velocity_rad_per_s = reading_.gyro_rad_per_s;
  r.linear_acceleration_mps2 = reading_.accel_mps2;
  return r;
}

}  // namespace evogait::live
