#include "evogait/export/naoqi_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "evogait/common/error.h"

namespace evogait::exporter {
namespace {

std::string Number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double Smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

// Four significant digits: enough to see how far a sample is out of range.
std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string Time(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

}  // namespace

void Validate(const ExportOptions& o) {
  auto range = [](double v, double lo, double hi, const char* name) {
    if (!std::isfinite(v) || v < lo || v > hi)
      ThrowInvalid(std::string(name) + ": " + FormatNumber(v) + " is outside [" + FormatNumber(lo) + ", " +
                   FormatNumber(hi) + "]");
  };
  range(o.duration_s, 0.01, 600.0, "duration_s");
  range(o.blend_s, 0.0, 10.0, "blend_s");
  range(o.blend_out_s, 0.0, 10.0, "blend_out_s");
  range(o.rate_hz, 1.0, 1000.0, "rate_hz");
  range(o.speed_margin, 0.1, 10.0, "speed_margin");
}

JointTimeline ExportTimeline(const robot::RobotModel& robot, const gait::Genome& genome,
                             const ExportOptions& options) {
  Validate(options);
  gait::Validate(genome);
  JointTimeline t;
  std::array<const robot::Joint*, gait::kLegJointCount> joints{};
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
    t.names[j] = std::string(gait::LegJointName(static_cast<gait::LegJoint>(j)));
    joints[j] = &robot.JointNamed(t.names[j]);
  }
  const gait::GaitPattern pattern = gait::MakePattern(genome);
  const gait::LegTargets standing = gait::NeutralPosture();
  const double dt = 1.0 / options.rate_hz;
  const auto gait_samples = static_cast<long long>(std::llround(options.duration_s * options.rate_hz));
  const auto out_samples = static_cast<long long>(std::llround(options.blend_out_s * options.rate_hz));
  t.gait_end_s = static_cast<double>(gait_samples) * dt;
  gait::LegTargets last_gait{};
  // Sample k is at time (k + 1) dt: NAOqi's times must be > 0, and time 0 is the standing
  // posture the script moves to first.
  for (long long k = 1; k <= gait_samples; ++k) {
    const double time = static_cast<double>(k) * dt;
    last_gait = gait::BlendedTargets(pattern, time, options.blend_s);
    t.times_s.push_back(time);
    t.angles_rad.push_back(last_gait);
  }
  for (long long k = 1; k <= out_samples; ++k) {
    const double s = Smoothstep(static_cast<double>(k) / static_cast<double>(out_samples));
    gait::LegTargets q{};
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) q[j] = last_gait[j] + s * (standing[j] - last_gait[j]);
    t.times_s.push_back(t.gait_end_s + static_cast<double>(k) * dt);
    t.angles_rad.push_back(q);
  }
  // The real robot's limits, sample by sample.
  gait::LegTargets previous = standing;
  double previous_time = 0.0;
  for (std::size_t i = 0; i < t.times_s.size(); ++i) {
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j) {
      const robot::Joint& joint = *joints[j];
      const double q = t.angles_rad[i][j];
      if (q < joint.lower_rad - 1e-12 || q > joint.upper_rad + 1e-12)
        ThrowInvalid(t.names[j] + " at " + Time(t.times_s[i]) + ": " + Short(q) + " rad is outside the joint's range [" +
                     Short(joint.lower_rad) + ", " + Short(joint.upper_rad) + "] rad");
      const double speed = std::fabs(q - previous[j]) / (t.times_s[i] - previous_time);
      const double max_speed = options.speed_margin * joint.velocity_limit_rad_per_s;
      if (speed > max_speed)
        ThrowInvalid(t.names[j] + " at " + Time(t.times_s[i]) + ": " + Short(speed) +
                     " rad/s is above the joint's maximum speed of " + Short(max_speed) + " rad/s");
    }
    previous = t.angles_rad[i];
    previous_time = t.times_s[i];
  }
  return t;
}

nlohmann::json ToJson(const JointTimeline& t, const Provenance& p) {
  nlohmann::json angles = nlohmann::json::array();
  for (const auto& row : t.angles_rad) angles.push_back(row);
  return {{"provenance", {{"genome", p.genome}, {"source", p.source}, {"seed", p.seed}, {"commit", p.commit}}},
          {"names", t.names},
          {"times_s", t.times_s},
          {"gait_end_s", t.gait_end_s},
          {"angles_rad", angles}};
}

std::string ToCsv(const JointTimeline& t, const Provenance& p) {
  std::ostringstream out;
  out << "# evogait gait export: " << p.source << ", seed " << p.seed << ", commit " << p.commit << "\n";
  out << "# genome: " << p.genome.dump() << "\n";
  out << "time_s";
  for (const auto& n : t.names) out << "," << n;
  out << "\n";
  for (std::size_t i = 0; i < t.times_s.size(); ++i) {
    out << Number(t.times_s[i]);
    for (double q : t.angles_rad[i]) out << "," << Number(q);
    out << "\n";
  }
  return out.str();
}

std::string ToNaoqiPython(const JointTimeline& t, const Provenance& p) {
  std::ostringstream names, angles, times, standing;
  for (std::size_t j = 0; j < t.names.size(); ++j) {
    names << (j ? ", " : "") << "\"" << t.names[j] << "\"";
    const auto neutral = gait::NeutralPosture();
    standing << (j ? ", " : "") << Number(neutral[j]);
    angles << (j ? ",\n    " : "") << "[";
    times << (j ? ",\n    " : "") << "[";
    for (std::size_t i = 0; i < t.times_s.size(); ++i) {
      angles << (i ? ", " : "") << Number(t.angles_rad[i][j]);
      times << (i ? ", " : "") << Number(t.times_s[i]);
    }
    angles << "]";
    times << "]";
  }
  std::string genome = p.genome.dump();
  std::ostringstream s;
  s << "#!/usr/bin/env python\n"
    << "# -*- coding: utf-8 -*-\n"
    << "\"\"\"A walking gait exported by evogait for a real Nao (NAOqi Python SDK, Python 2.7 or 3).\n\n"
    << "Source: " << p.source << "\n"
    << "Trial seed: " << p.seed << "\n"
    << "Commit: " << p.commit << "\n"
    << "Genome: " << genome << "\n\n"
    << "The 12 leg joints, in radians: from the standing posture, blended into the gait as in the\n"
    << "simulated trial, the gait until " << Number(t.gait_end_s) << " s, then blended back to standing.\n"
    << "Every angle and joint speed is within the real joint's limits.\n\n"
    << "Usage: python " << "gait.py --ip ROBOT_IP [--port 9559]\n"
    << "Stand clear and hold the robot's harness the first time: an open-loop gait has no balance\n"
    << "control.\n"
    << "\"\"\"\n"
    << "from __future__ import print_function\n\n"
    << "import argparse\n\n"
    << "NAMES = [" << names.str() << "]\n"
    << "STANDING = [" << standing.str() << "]\n"
    << "ANGLES = [\n    " << angles.str() << "]\n"
    << "TIMES = [\n    " << times.str() << "]\n"
    << "GAIT_END_S = " << Number(t.gait_end_s) << "\n\n\n"
    << "def main():\n"
    << "    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])\n"
    << "    parser.add_argument(\"--ip\", required=True, help=\"the robot's address\")\n"
    << "    parser.add_argument(\"--port\", type=int, default=9559)\n"
    << "    args = parser.parse_args()\n"
    << "    from naoqi import ALProxy\n"
    << "    motion = ALProxy(\"ALMotion\", args.ip, args.port)\n"
    << "    posture = ALProxy(\"ALRobotPosture\", args.ip, args.port)\n"
    << "    motion.wakeUp()\n"
    << "    motion.setStiffnesses(\"Body\", 1.0)\n"
    << "    posture.goToPosture(\"StandInit\", 0.5)\n"
    << "    print(\"going to the start posture\")\n"
    << "    motion.angleInterpolation(NAMES, [[a] for a in STANDING], [[2.0]] * len(NAMES), True)\n"
    << "    print(\"playing the gait (%.1f s)\" % TIMES[0][-1])\n"
    << "    motion.angleInterpolation(NAMES, ANGLES, TIMES, True)\n"
    << "    print(\"back to standing\")\n"
    << "    posture.goToPosture(\"StandInit\", 0.5)\n"
    << "    motion.rest()\n\n\n"
    << "if __name__ == \"__main__\":\n"
    << "    main()\n";
  return s.str();
}

std::string BuildCommit() {
#ifdef EVOGAIT_COMMIT
  return EVOGAIT_COMMIT;
#else
  return "unknown";
#endif
}

}  // namespace evogait::exporter
