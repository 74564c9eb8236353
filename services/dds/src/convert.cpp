#include "evogait/dds/convert.h"

namespace evogait::dds {

msg::GaitGenes ToMsg(const gait::Genome& g) {
  msg::GaitGenes m;
  m.frequency_hz(g.frequency_hz);
  m.hip_pitch_amplitude_deg(g.hip_pitch_amplitude_deg);
  m.hip_pitch_offset_deg(g.hip_pitch_offset_deg);
  m.knee_pitch_amplitude_deg(g.knee_pitch_amplitude_deg);
  m.knee_pitch_phase_rad(g.knee_pitch_phase_rad);
  m.knee_pitch_offset_deg(g.knee_pitch_offset_deg);
  m.ankle_pitch_amplitude_deg(g.ankle_pitch_amplitude_deg);
  m.ankle_pitch_phase_rad(g.ankle_pitch_phase_rad);
  m.ankle_pitch_offset_deg(g.ankle_pitch_offset_deg);
  m.swing_amplitude(g.swing_amplitude);
  return m;
}

gait::Genome FromMsg(const msg::GaitGenes& m) {
  gait::Genome g;
  g.frequency_hz = m.frequency_hz();
  g.hip_pitch_amplitude_deg = m.hip_pitch_amplitude_deg();
  g.hip_pitch_offset_deg = m.hip_pitch_offset_deg();
  g.knee_pitch_amplitude_deg = m.knee_pitch_amplitude_deg();
  g.knee_pitch_phase_rad = m.knee_pitch_phase_rad();
  g.knee_pitch_offset_deg = m.knee_pitch_offset_deg();
  g.ankle_pitch_amplitude_deg = m.ankle_pitch_amplitude_deg();
  g.ankle_pitch_phase_rad = m.ankle_pitch_phase_rad();
  g.ankle_pitch_offset_deg = m.ankle_pitch_offset_deg();
  g.swing_amplitude = m.swing_amplitude();
  return g;
}

void FillResult(const sim::TrialResult& r, msg::EvaluationResult& m) {
  const auto& i = r.indicators;
  m.distance_m(i.distance_m);
  m.speed_mps(i.speed_mps);
  m.lateral_deviation_m(i.lateral_deviation_m);
  m.accumulated_deviation_m(i.accumulated_deviation_m);
  m.fell(i.fell);
  m.fall_time_s(i.fall_time_s);
  m.gait_time_s(i.gait_time_s);
  m.max_tilt_deg(i.max_tilt_deg);
  m.min_torso_height_m(i.min_torso_height_m);
  m.fitness(r.fitness);
  m.sim_time_s(r.sim_time_s);
  m.physics_steps(r.physics_steps);
  m.foot_slip_mps(i.foot_slip_mps);
  m.flight_share(i.flight_share);
}

sim::TrialResult ResultFromMsg(const msg::EvaluationResult& m) {
  sim::TrialResult r;
  auto& i = r.indicators;
  i.distance_m = m.distance_m();
  i.speed_mps = m.speed_mps();
  i.lateral_deviation_m = m.lateral_deviation_m();
  i.accumulated_deviation_m = m.accumulated_deviation_m();
  i.fell = m.fell();
  i.fall_time_s = m.fall_time_s();
  i.gait_time_s = m.gait_time_s();
  i.max_tilt_deg = m.max_tilt_deg();
  i.min_torso_height_m = m.min_torso_height_m();
  r.fitness = m.fitness();
  r.sim_time_s = m.sim_time_s();
  r.physics_steps = m.physics_steps();
  i.foot_slip_mps = m.foot_slip_mps();
  i.flight_share = m.flight_share();
  return r;
}

}  // namespace evogait::dds
