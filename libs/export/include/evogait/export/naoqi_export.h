// A gait exported for a real Nao: the joint timeline of the 12 leg joints under their NAOqi
// names (the URDF's), in radians, sampled at rate_hz:
//   1. from the standing posture (gait::NeutralPosture), blended into the gait exactly as a
//      trial does (gait::BlendedTargets with the trial's blend_s);
//   2. the gait for duration_s in all;
//   3. a blend back to standing over blend_out_s (the same smoothstep, from the gait's last
//      targets to the standing posture).
// Every sample is checked against the real joint's limits (the robot model's URDF lower/upper
// angle and velocity limit): an angle outside them, or a speed between two samples above the
// joint's maximum, is refused with Error(kInvalidArgument) naming the joint and the time.
// Pure: no I/O; the forms (NAOqi Python script, JSON, CSV) are strings.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evogait/gait/cpg.h"
#include "evogait/gait/genome.h"
#include "evogait/robot/robot_model.h"

namespace evogait::exporter {

struct ExportOptions {
  double duration_s = 10.0;   // gait time, blend-in included (as in a trial)
  double blend_s = 1.0;       // blend from standing into the gait (the trial's default)
  double blend_out_s = 1.0;   // blend back to standing after the gait
  double rate_hz = 50.0;      // samples per second
  double speed_margin = 1.0;  // a joint may move at most speed_margin x its velocity limit
};
void Validate(const ExportOptions& o);  // throws Error(kInvalidArgument) naming the field

struct JointTimeline {
  std::array<std::string, gait::kLegJointCount> names;  // NAOqi names, LegJoint order
  std::vector<double> times_s;                          // from the standing posture; > 0, increasing
  std::vector<gait::LegTargets> angles_rad;             // one row per time
  double gait_end_s = 0.0;                              // where the blend back to standing starts
};

// The timeline of `genome` on `robot`; throws Error(kInvalidArgument) for a gait the real
// robot cannot follow (joint and time named) or bad options.
JointTimeline ExportTimeline(const robot::RobotModel& robot, const gait::Genome& genome,
                             const ExportOptions& options);

// Where an export came from, written at the top of every form.
struct Provenance {
  nlohmann::json genome;    // the genome's JSON
  std::string source;       // e.g. the genome file, or "evaluation 42 of results.sqlite"
  std::uint64_t seed = 0;   // the trial seed the genome was evaluated with
  std::string commit;       // the program's source commit
};

// A runnable script for the NAOqi Python SDK (Python 2.7 or 3): wakes the robot, sets the leg
// stiffness, goes to the start posture, plays the timeline with
// ALMotion.angleInterpolation(names, angleLists, timeLists, True), returns to standing and
// rests. Usage: python gait.py --ip ROBOT_IP [--port 9559].
std::string ToNaoqiPython(const JointTimeline& t, const Provenance& p);
// A feedback gait (gait::ClosedLoop) runs its controller on the robot instead: the loop of
// gait/controller.h, transcribed to Python (the same equations, in the same order; a test runs
// both on the same readings), reading the gyrometer through ALMemory and commanding the leg
// joints with ALMotion.setAngles at loop_rate_hz.
struct FeedbackLoop {
  // The fastest loop the script holds on the robot: a Python loop on the Nao's CPU, with one
  // ALMemory read and one setAngles per period, keeps 50 Hz (ALMotion itself runs every 10 ms).
  static constexpr double kMaxLoopRateHz = 50.0;
  // A gait cycle is sampled at least this many times, so that setAngles' steps follow the sine.
  static constexpr double kSamplesPerCycle = 20.0;
  double loop_rate_hz = 50.0;
  // What the script assumes between the robot's motion and the joint acting on a command: the
  // inertial reading through ALMemory (one DCM cycle, 10 ms), a setAngles reaching the motor
  // board (ALMotion's and the DCM's cycles, 20 ms), and half a loop period on average.
  double sensor_latency_s = 0.01;
  double command_latency_s = 0.02;
  double AssumedLatencyS() const { return sensor_latency_s + command_latency_s + 0.5 / loop_rate_hz; }
};
// The loop rate a gait needs: kSamplesPerCycle per gait cycle.
double RequiredLoopRateHz(const gait::Genome& genome);
// Throws Error(kInvalidArgument) when the loop rate is above kMaxLoopRateHz, or the gait needs a
// faster loop than loop_rate_hz (naming both rates).
std::string ToNaoqiFeedbackPython(const gait::Genome& genome, const JointTimeline& nominal, const ExportOptions& options,
                                  const FeedbackLoop& loop, const Provenance& p);
// The script for this genome: the feedback loop for a feedback gait, the timeline otherwise.
std::string ToNaoqiScript(const gait::Genome& genome, const JointTimeline& timeline, const ExportOptions& options,
                          const Provenance& p);

// {"provenance": {...}, "names": [...], "times_s": [...], "angles_rad": [[12 per time]...]}
nlohmann::json ToJson(const JointTimeline& t, const Provenance& p);
// A header line "time_s,<12 names>", then one line per sample; provenance in '#' comments.
std::string ToCsv(const JointTimeline& t, const Provenance& p);

// The source commit this program was built from ("unknown" outside a git checkout).
std::string BuildCommit();

}  // namespace evogait::exporter
