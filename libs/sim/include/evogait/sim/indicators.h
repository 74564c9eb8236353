// The paper's quality indicators of a trial, computed from samples of the torso's pose taken
// at the control rate during the gait phase. Pure maths, no physics: tests feed it synthetic
// trajectories.
//
// With (x0, y0) the torso's ground position at gait start, x the walking direction (the robot
// starts facing +x) and T the gait time actually run (up to the fall, if any):
//   distance_m              = x(T) - x0                       (negative when walking backwards)
//   speed_mps               = distance_m / T
//   lateral_deviation_m     = |y(T) - y0|                     (lineality)
//   accumulated_deviation_m = (1/T) * integral_0^T |y(t) - y0| dt   (stability: the deviation
//                             accumulated along the walk, normalised by the time so it stays in
//                             metres and comparable between trial lengths; trapezoidal rule)
//   fell / fall_time_s      = first sample with torso height < h_min or tilt > tilt_max
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace evogait::sim {

struct TorsoSample {
  double t_s;       // gait time
  double x_m, y_m;  // ground position of the torso frame
  double z_m;       // height of the torso frame
  double tilt_rad;  // angle between the torso's z axis and the world's vertical
};

struct FallLimits {
  double min_torso_height_m;
  double max_tilt_rad;
};

struct Indicators {
  double distance_m = 0.0;
  double speed_mps = 0.0;
  double lateral_deviation_m = 0.0;
  double accumulated_deviation_m = 0.0;
  bool fell = false;
  double fall_time_s = -1.0;  // gait time of the fall, -1 if none
  double gait_time_s = 0.0;
  double max_tilt_deg = 0.0;
  double min_torso_height_m = 0.0;
  // Artefact indicators (ArtefactAccumulator): how much of the motion a real robot would not
  // reproduce.
  double foot_slip_mps = 0.0;  // mean horizontal speed of the soles while they touch the ground
  double flight_share = 0.0;   // share of the gait time with neither sole on the ground
  // Steps (ArtefactAccumulator): touchdowns of a sole that had lifted clear of the ground.
  double step_frequency_hz = 0.0;  // steps per second of gait time
  double step_length_m = 0.0;      // distance_m per step (0 without steps)
  double swing_clearance_m = 0.0;  // median over the steps of the swing sole's highest lift (0 without)
  // The centre of pressure (CopAccumulator).
  double cop_margin_min_m = 0.0;   // its least distance inside the support polygon while standing on it
  double cop_within_share = 0.0;   // share of that time with the CoP at least 5 mm inside
  // Energy (EnergyAccumulator).
  double mechanical_work_j = 0.0;  // positive work of the joint motors over the gait
  double cost_of_transport = 0.0;  // mechanical_work_j / (m g max(distance_m, 0.01 m))
};

// Artefact indicators from the sole corners, sampled at the control rate. A corner touches
// the ground when it is lower than contact_height_m. Over each interval between two samples:
// a corner touching at both ends that moved horizontally by d is sliding at d / dt (a foot
// rolling over an edge keeps that edge's corners still, so rolling is not slip); a sole with
// any corner touching at the end is in contact. foot_slip_mps = the mean over soles in contact
// of their touching corners' mean sliding speed; flight_share = the share of intervals that
// end with neither sole in contact. A step is a sole touching down after all its corners were
// higher than lift_height_m: step_frequency_hz = steps / time, step_length_m = distance / steps.
// A step's clearance is the highest its sole's lowest corner rose while no corner touched:
// swing_clearance_m is the median over the steps. A shuffle whose feet never clear
// lift_height_m takes no steps at all.
struct SoleSample {
  std::array<double, 4> x_m, y_m, z_m;  // the four bottom corners
};

class ArtefactAccumulator {
 public:
  explicit ArtefactAccumulator(double contact_height_m = 0.001, double lift_height_m = 0.005)
      : contact_height_m_(contact_height_m), lift_height_m_(lift_height_m) {}
  void Add(double t_s, const SoleSample& left, const SoleSample& right);
  // Writes foot_slip_mps, flight_share, step_frequency_hz, step_length_m and swing_clearance_m
  // into `ind` (step_length_m uses ind.distance_m).
  void Finish(Indicators& ind) const;

 private:
  double contact_height_m_;
  double lift_height_m_;
  bool lifted_[2] = {false, false};
  double swing_peak_m_[2] = {0.0, 0.0};  // the current swing's highest lowest corner
  std::vector<double> clearances_m_;     // one per step
  long long steps_ = 0;
  bool started_ = false;
  double last_t_ = 0.0;
  SoleSample last_[2]{};
  double slip_m_ = 0.0, contact_s_ = 0.0, flight_s_ = 0.0, total_s_ = 0.0;
};

// The centre of pressure inside the support polygon, sampled at the control rate from the
// ground's contact forces on the soles. At each sample with the robot on the ground (the normal
// forces add up to at least a tenth of its weight): CoP = sum f_i p_i / sum f_i over the contact
// points (ground x, y); the support polygon is the convex hull of the bottom corners of the
// soles that carry any force; the margin is the CoP's signed distance to the polygon's boundary
// (> 0 inside). cop_margin_min_m is the least margin, cop_within_share the share of those
// samples with a margin of at least inner_margin_m (a foot on its edge is tipping, not standing).
// With no such sample both are 0.
struct CopSample {
  std::vector<std::array<double, 2>> points_xy_m;  // contact points
  std::vector<double> normal_forces_n;             // one per point
  std::vector<std::array<double, 2>> support_xy_m;  // corners of the soles in contact
};
// Signed distance of p to the convex hull of `points` (> 0 inside). A hull of fewer than three
// points (a segment or a point) has no inside: the distance is negative.
double SignedDistanceToHull(const std::array<double, 2>& p, std::vector<std::array<double, 2>> points);

class CopAccumulator {
 public:
  explicit CopAccumulator(double weight_n, double inner_margin_m = 0.005)
      : min_force_n_(0.1 * weight_n), inner_margin_m_(inner_margin_m) {}
  void Add(const CopSample& s);
  void Finish(Indicators& ind) const;

 private:
  double min_force_n_;
  double inner_margin_m_;
  long long samples_ = 0, within_ = 0;
  double min_margin_m_ = 0.0;
};

// Mechanical work of the joint motors: the integral over the gait of sum_j max(0, tau_j w_j), the
// positive work only (the Nao's motors do not recover energy when braking), from the motor
// torques and joint speeds after each physics step. The cost of transport is that work over
// weight times distance, the dimensionless figure for comparing gaits across robots; a distance
// under 1 cm counts as 1 cm, so a gait that does not move has a large cost, not an infinite one.
class EnergyAccumulator {
 public:
  void Add(const double* torque_n_m, const double* speed_rad_per_s, std::size_t joints, double dt_s);
  // Writes mechanical_work_j and cost_of_transport into `ind` (uses ind.distance_m).
  void Finish(Indicators& ind, double mass_kg, double gravity_mps2) const;

 private:
  double work_j_ = 0.0;
};

// Incremental form used inside trials (no trajectory kept in memory).
class IndicatorAccumulator {
 public:
  explicit IndicatorAccumulator(FallLimits limits) : limits_(limits) {}
  // Adds the next sample (t_s increasing); returns true once the robot has fallen.
  bool Add(const TorsoSample& s);
  bool fallen() const { return fell_; }
  Indicators Finish() const;

 private:
  FallLimits limits_;
  bool started_ = false;
  bool fell_ = false;
  TorsoSample first_{}, last_{};
  double integral_m_s_ = 0.0;
  double fall_time_s_ = -1.0;
  double max_tilt_rad_ = 0.0;
  double min_height_m_ = 0.0;
};

Indicators ComputeIndicators(const std::vector<TorsoSample>& samples, FallLimits limits);

}  // namespace evogait::sim
