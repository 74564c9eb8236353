#include "evogait/sim/indicators.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evogait::sim {

bool IndicatorAccumulator::Add(const TorsoSample& s) {
  if (fell_) return true;
  if (!started_) {
    started_ = true;
    first_ = s;
    last_ = s;
    min_height_m_ = s.z_m;
  } else {
    const double a = std::fabs(last_.y_m - first_.y_m);
    const double b = std::fabs(s.y_m - first_.y_m);
    integral_m_s_ += 0.5 * (a + b) * (s.t_s - last_.t_s);
    last_ = s;
  }
  max_tilt_rad_ = std::max(max_tilt_rad_, s.tilt_rad);
  min_height_m_ = std::min(min_height_m_, s.z_m);
  if (s.z_m < limits_.min_torso_height_m || s.tilt_rad > limits_.max_tilt_rad) {
    fell_ = true;
    fall_time_s_ = s.t_s;
  }
  return fell_;
}

Indicators IndicatorAccumulator::Finish() const {
  Indicators out;
  if (!started_) return out;
  out.gait_time_s = last_.t_s - first_.t_s;
  out.distance_m = last_.x_m - first_.x_m;
  out.lateral_deviation_m = std::fabs(last_.y_m - first_.y_m);
  if (out.gait_time_s > 0.0) {
    out.speed_mps = out.distance_m / out.gait_time_s;
    out.accumulated_deviation_m = integral_m_s_ / out.gait_time_s;
  }
  out.fell = fell_;
  out.fall_time_s = fall_time_s_;
  out.max_tilt_deg = max_tilt_rad_ * 180.0 / std::numbers::pi;
  out.min_torso_height_m = min_height_m_;
  return out;
}

void ArtefactAccumulator::Add(double t_s, const SoleSample& left, const SoleSample& right) {
  const SoleSample now[2] = {left, right};
  if (started_) {
    const double dt = t_s - last_t_;
    bool any = false;
    for (int k = 0; k < 2; ++k) {
      double moved = 0.0;
      int touching = 0;
      bool contact = false;
      for (std::size_t c = 0; c < 4; ++c) {
        const bool after = now[k].z_m[c] < contact_height_m_;
        contact = contact || after;
        if (after && last_[k].z_m[c] < contact_height_m_) {
          moved += std::hypot(now[k].x_m[c] - last_[k].x_m[c], now[k].y_m[c] - last_[k].y_m[c]);
          ++touching;
        }
      }
      any = any || contact;
      bool all_high = true;
      double lowest = now[k].z_m[0];
      for (std::size_t c = 0; c < 4; ++c) {
        all_high = all_high && now[k].z_m[c] > lift_height_m_;
        lowest = std::min(lowest, now[k].z_m[c]);
      }
      if (all_high) lifted_[k] = true;
      if (!contact) swing_peak_m_[k] = std::max(swing_peak_m_[k], lowest);
      if (contact && lifted_[k]) {
        ++steps_;
        clearances_m_.push_back(swing_peak_m_[k]);
        lifted_[k] = false;
      }
      if (contact) swing_peak_m_[k] = 0.0;
      if (touching > 0) {
        slip_m_ += moved / touching;  // the sole's mean sliding distance over this interval
        contact_s_ += dt;
      }
    }
    if (!any) flight_s_ += dt;
    total_s_ += dt;
  }
  started_ = true;
  last_t_ = t_s;
  last_[0] = left;
  last_[1] = right;
}

void ArtefactAccumulator::Finish(Indicators& ind) const {
  ind.foot_slip_mps = contact_s_ > 0.0 ? slip_m_ / contact_s_ : 0.0;
  ind.flight_share = total_s_ > 0.0 ? flight_s_ / total_s_ : 0.0;
  ind.step_frequency_hz = total_s_ > 0.0 ? static_cast<double>(steps_) / total_s_ : 0.0;
  ind.step_length_m = steps_ > 0 ? ind.distance_m / static_cast<double>(steps_) : 0.0;
  if (!clearances_m_.empty()) {  // the median: the lower middle for an even count, then the mean
    std::vector<double> c = clearances_m_;
    std::sort(c.begin(), c.end());
    const std::size_t n = c.size();
    ind.swing_clearance_m = n % 2 == 1 ? c[n / 2] : 0.5 * (c[n / 2 - 1] + c[n / 2]);
  }
}

void EnergyAccumulator::Add(const double* torque_n_m, const double* speed_rad_per_s, std::size_t joints,
                            double dt_s) {
  double power_w = 0.0;
  for (std::size_t j = 0; j < joints; ++j) power_w += std::max(0.0, torque_n_m[j] * speed_rad_per_s[j]);
  work_j_ += power_w * dt_s;
}

void EnergyAccumulator::Finish(Indicators& ind, double mass_kg, double gravity_mps2) const {
  ind.mechanical_work_j = work_j_;
  const double weight_n = mass_kg * gravity_mps2;
  ind.cost_of_transport = weight_n > 0.0 ? work_j_ / (weight_n * std::max(ind.distance_m, 0.01)) : 0.0;
}

Indicators ComputeIndicators(const std::vector<TorsoSample>& samples, FallLimits limits) {
  IndicatorAccumulator acc(limits);
  for (const auto& s : samples) {
    if (acc.Add(s)) break;
  }
  return acc.Finish();
}

}  // namespace evogait::sim
