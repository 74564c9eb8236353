#include "evogait/sim/indicators.h"

#include <algorithm>
#include <limits>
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

double SignedDistanceToHull(const std::array<double, 2>& p, std::vector<std::array<double, 2>> pts) {
  using P = std::array<double, 2>;
  auto cross = [](const P& o, const P& a, const P& b) { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  std::vector<P> hull;  // Andrew's monotone chain, counter-clockwise
  if (pts.size() < 3) {
    hull = pts;
  } else {
    hull.resize(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
      hull[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
      while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
      hull[k++] = pts[i];
    }
    hull.resize(k - 1);
  }
  if (hull.empty()) return -std::numeric_limits<double>::max();
  auto segment = [&](const P& a, const P& b) {  // distance from p to the segment ab
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    const double u = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy);
  };
  double d = std::numeric_limits<double>::max();
  bool inside = hull.size() >= 3;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const P& a = hull[i];
    const P& b = hull[(i + 1) % hull.size()];
    d = std::min(d, segment(a, b));
    if (cross(a, b, p) < 0) inside = false;
  }
  return inside ? d : -d;
}

void CopAccumulator::Add(const CopSample& s) {
  double f = 0.0, x = 0.0, y = 0.0;
  for (std::size_t i = 0; i < s.points_xy_m.size(); ++i) {
    f += s.normal_forces_n[i];
    x += s.normal_forces_n[i] * s.points_xy_m[i][0];
    y += s.normal_forces_n[i] * s.points_xy_m[i][1];
  }
  if (f < min_force_n_ || f <= 0.0) return;
  const double margin = SignedDistanceToHull({x / f, y / f}, s.support_xy_m);
  min_margin_m_ = samples_ == 0 ? margin : std::min(min_margin_m_, margin);
  ++samples_;
  if (margin >= inner_margin_m_) ++within_;
}

void CopAccumulator::Finish(Indicators& ind) const {
  ind.cop_margin_min_m = samples_ > 0 ? min_margin_m_ : 0.0;
  ind.cop_within_share = samples_ > 0 ? static_cast<double>(within_) / static_cast<double>(samples_) : 0.0;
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
