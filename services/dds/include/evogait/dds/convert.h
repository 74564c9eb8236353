// Conversions between evogait's core types and the IDL messages.
#pragma once

#include <evogait.h>

#include "evogait/gait/genome.h"
#include "evogait/common/error.h"
#include "evogait/sim/conditions.h"
#include "evogait/sim/job.h"
#include "evogait/sim/options.h"
#include "evogait/sim/trial_result.h"

namespace evogait::dds {

// The ten genes into and out of a message with one accessor per gene under its Table I name:
// the ROS 2 message of the live robot (evogait_msgs::msg::dds_::GaitCommand_, whose .msg file is
// the interface ROS users build against). msg::GaitGenes is generated from the genes'
// declaration and converted by ToMsg/FromMsg below.
template <class M>
void GenesToFields(const gait::Genome& g, M& m) {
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
  m.ankle_pitch_gyro_gain_s(g.ankle_pitch_gyro_gain_s);
  m.ankle_roll_gyro_gain_s(g.ankle_roll_gyro_gain_s);
  m.hip_roll_gyro_gain_s(g.hip_roll_gyro_gain_s);
  m.heading_gain_per_rad(g.heading_gain_per_rad);
}
template <class M>
gait::Genome GenesFromFields(const M& m) {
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
  g.ankle_pitch_gyro_gain_s = m.ankle_pitch_gyro_gain_s();
  g.ankle_roll_gyro_gain_s = m.ankle_roll_gyro_gain_s();
  g.hip_roll_gyro_gain_s = m.hip_roll_gyro_gain_s();
  g.heading_gain_per_rad = m.heading_gain_per_rad();
  return g;
}

msg::GaitGenes ToMsg(const gait::Genome& g);
gait::Genome FromMsg(const msg::GaitGenes& m);

// The options as their generated messages (idl/evogait_types.idl), field for field.
msg::TrialOptions ToMsg(const sim::TrialOptions& o);
msg::RobustOptions ToMsg(const sim::RobustOptions& o);

// The job's genome, options and robust options into a request (ids, worker and protocol
// version untouched). A recorded job is one nominal trial: its robust options are not sent.
void FillRequest(const sim::Job& job, msg::EvaluationRequest& r);

// Fills a result message from a job's outcome: one name/value pair per row of sim::kIndicators,
// the recorded trajectory and every condition's outcome (request id, worker, ok, error and wall
// time untouched).
void FillResult(const sim::JobResult& r, msg::EvaluationResult& m);
// The indicators alone: those it does not know are ignored (a newer worker); a missing one, or
// a count that is not an integer or a flag that is not 0 or 1, throws Error(kUnsupportedVersion).
sim::TrialResult ResultFromMsg(const msg::EvaluationResult& m);
// The whole outcome: the indicators as ResultFromMsg reads them, the trajectory and the
// conditions; a malformed trajectory or condition throws Error(kUnsupportedVersion).
sim::JobResult JobResultFromMsg(const msg::EvaluationResult& m);

// What a worker runs for one evaluation request, each part validated.
// Throws Error(kUnsupportedVersion) for another protocol_version and Error(kInvalidArgument)
// naming the field for bad options or a bad genome.
sim::Job JobFromRequest(const msg::EvaluationRequest& r);

// Error codes on the wire and back (msg::ERROR_NONE reads as kInternal).
msg::ErrorCode ToMsg(ErrorCode code);
ErrorCode FromMsg(msg::ErrorCode code);
// The error a refused result (ok == false) stands for, naming the worker.
Error ErrorFromResult(const msg::EvaluationResult& m);

}  // namespace evogait::dds
