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

// The start of every script's main(): its arguments, the NAOqi proxies (ALMemory too when
// `memory`), and the robot woken, stiff and in its start posture.
std::string MainPreamble(bool memory) {
  std::string s =
      "def main():\n"
      "    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])\n"
      "    parser.add_argument(\"--ip\", required=True, help=\"the robot's address\")\n"
      "    parser.add_argument(\"--port\", type=int, default=9559)\n"
      "    args = parser.parse_args()\n"
      "    from naoqi import ALProxy\n"
      "    motion = ALProxy(\"ALMotion\", args.ip, args.port)\n"
      "    posture = ALProxy(\"ALRobotPosture\", args.ip, args.port)\n";
  if (memory) s.append("    memory = ALProxy(\"ALMemory\", args.ip, args.port)\n");
  s.append(
      "    motion.wakeUp()\n"
      "    motion.setStiffnesses(\"Body\", 1.0)\n"
      "    posture.goToPosture(\"StandInit\", 0.5)\n"
      "    print(\"going to the start posture\")\n"
      "    motion.angleInterpolation(NAMES, [[a] for a in STANDING], [[2.0]] * len(NAMES), True)\n");
  return s;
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
    << MainPreamble(false)
    << "    print(\"playing the gait (%.1f s)\" % TIMES[0][-1])\n"
    << "    motion.angleInterpolation(NAMES, ANGLES, TIMES, True)\n"
    << "    print(\"back to standing\")\n"
    << "    posture.goToPosture(\"StandInit\", 0.5)\n"
    << "    motion.rest()\n\n\n"
    << "if __name__ == \"__main__\":\n"
    << "    main()\n";
  return s.str();
}

double RequiredLoopRateHz(const gait::Genome& genome) { return FeedbackLoop::kSamplesPerCycle * genome.frequency_hz; }

std::string ToNaoqiFeedbackPython(const gait::Genome& genome, const JointTimeline& nominal, const ExportOptions& options,
                                  const FeedbackLoop& loop, const Provenance& p) {
  if (!(loop.loop_rate_hz > 0.0) || loop.loop_rate_hz > FeedbackLoop::kMaxLoopRateHz)
    ThrowInvalid("loop_rate_hz: " + FormatNumber(loop.loop_rate_hz) + " Hz; a loop on the robot holds at most " +
                 FormatNumber(FeedbackLoop::kMaxLoopRateHz) + " Hz");
  const double need = RequiredLoopRateHz(genome);
  if (need > loop.loop_rate_hz * (1.0 + 1e-12))
    ThrowInvalid("frequency_hz: a " + FormatNumber(genome.frequency_hz) + " Hz gait needs a loop of " + FormatNumber(need) +
                 " Hz (" + FormatNumber(FeedbackLoop::kSamplesPerCycle) + " per cycle), above the script's " +
                 FormatNumber(loop.loop_rate_hz) + " Hz");
  const gait::GaitPattern g = gait::MakePattern(genome);
  const gait::LegTargets neutral = gait::NeutralPosture();
  std::ostringstream names, standing;
  for (std::size_t j = 0; j < nominal.names.size(); ++j) {
    names << (j ? ", " : "") << "\"" << nominal.names[j] << "\"";
    standing << (j ? ", " : "") << Number(neutral[j]);
  }
  std::ostringstream s;
  s << "#!/usr/bin/env python\n"
    << "# -*- coding: utf-8 -*-\n"
    << "\"\"\"A feedback walking gait exported by evogait for a real Nao (NAOqi Python SDK, Python 2.7 or 3).\n\n"
    << "Source: " << p.source << "\n"
    << "Trial seed: " << p.seed << "\n"
    << "Commit: " << p.commit << "\n"
    << "Genome: " << p.genome.dump() << "\n\n"
    << "The gait's controller runs here, on the robot: every " << Number(1000.0 / loop.loop_rate_hz)
    << " ms it reads the torso's gyrometer through ALMemory,\n"
    << "computes the 12 leg joints' targets (the CPG with the gyro and heading feedback of evogait's\n"
    << "gait/controller.h, the same equations) and sends them with ALMotion.setAngles.\n"
    << "Assumed latency from the robot's motion to the joints acting: " << Number(1000.0 * loop.AssumedLatencyS())
    << " ms (the inertial reading " << Number(1000.0 * loop.sensor_latency_s) << " ms,\n"
    << "a command reaching the motors " << Number(1000.0 * loop.command_latency_s) << " ms, half a loop period "
    << Number(500.0 / loop.loop_rate_hz) << " ms). The gait needs a loop of " << Number(need)
    << " Hz; this one runs at " << Number(loop.loop_rate_hz) << " Hz.\n"
    << "The script stops the gait and rests the robot if the torso tilts past 0.5 rad.\n\n"
    << "Usage: python gait.py --ip ROBOT_IP [--port 9559]\n"
    << "Stand clear and hold the robot's harness the first time.\n"
    << "\"\"\"\n"
    << "from __future__ import print_function\n\n"
    << "import argparse\nimport math\nimport time\n\n"
    << "NAMES = [" << names.str() << "]\n"
    << "STANDING = [" << standing.str() << "]\n"
    << "OMEGA = " << Number(g.omega_rad_per_s) << "\n"
    << "HIP = (" << Number(g.hip_amplitude_rad) << ", " << Number(g.hip_offset_rad) << ")\n"
    << "KNEE = (" << Number(g.knee_amplitude_rad) << ", " << Number(g.knee_phase_rad) << ", " << Number(g.knee_offset_rad) << ")\n"
    << "ANKLE = (" << Number(g.ankle_amplitude_rad) << ", " << Number(g.ankle_phase_rad) << ", " << Number(g.ankle_offset_rad)
    << ")\n"
    << "SWING_ROLL = " << Number(g.swing_roll_rad) << "\n"
    << "ANKLE_PITCH_GYRO_GAIN_S = " << Number(genome.ankle_pitch_gyro_gain_s) << "\n"
    << "ANKLE_ROLL_GYRO_GAIN_S = " << Number(genome.ankle_roll_gyro_gain_s) << "\n"
    << "HIP_ROLL_GYRO_GAIN_S = " << Number(genome.hip_roll_gyro_gain_s) << "\n"
    << "HEADING_GAIN_PER_RAD = " << Number(genome.heading_gain_per_rad) << "\n"
    << "BLEND_S = " << Number(options.blend_s) << "\n"
    << "DURATION_S = " << Number(options.duration_s) << "\n"
    << "BLEND_OUT_S = " << Number(options.blend_out_s) << "\n"
    << "LOOP_RATE_HZ = " << Number(loop.loop_rate_hz) << "\n"
    << "GYRO_KEYS = [\"Device/SubDeviceList/InertialSensor/GyroscopeX/Sensor/Value\",\n"
    << "             \"Device/SubDeviceList/InertialSensor/GyroscopeY/Sensor/Value\",\n"
    << "             \"Device/SubDeviceList/InertialSensor/GyroscopeZ/Sensor/Value\"]\n"
    << "ANGLE_KEYS = [\"Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value\",\n"
    << "              \"Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value\"]\n"
    << "# Leg joint order: L HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll, then R.\n"
    << "L_ANKLE_PITCH, L_ANKLE_ROLL, L_HIP_ROLL = 4, 5, 1\n"
    << "R_ANKLE_PITCH, R_ANKLE_ROLL, R_HIP_ROLL = 10, 11, 7\n\n\n"
    << "def blend_factor(t):\n"
    << "    if BLEND_S <= 0.0 or t >= BLEND_S:\n"
    << "        return 1.0\n"
    << "    u = 0.0 if t < 0.0 else t / BLEND_S\n"
    << "    return u * u * (3.0 - 2.0 * u)\n\n\n"
    << "def cpg(t, scale_left, scale_right):\n"
    << "    \"\"\"The paper's CPG (cpg.h): the left leg is the right half a period later.\"\"\"\n"
    << "    q = [0.0] * 12\n"
    << "    phi_r = OMEGA * t\n"
    << "    for phi, sign, scale, base in ((phi_r, 1.0, scale_right, 6), (phi_r - math.pi, -1.0, scale_left, 0)):\n"
    << "        q[base] = 0.0\n"
    << "        q[base + 2] = HIP[1] + scale * HIP[0] * math.sin(phi)\n"
    << "        q[base + 3] = KNEE[2] + KNEE[0] * math.sin(phi + KNEE[1])\n"
    << "        q[base + 4] = ANKLE[2] + ANKLE[0] * math.sin(phi + ANKLE[1])\n"
    << "        roll = sign * SWING_ROLL * math.sin(phi + math.pi / 2.0)\n"
    << "        q[base + 1] = roll\n"
    << "        q[base + 5] = -roll\n"
    << "    return q\n\n\n"
    << "class Controller(object):\n"
    << "    \"\"\"gait/controller.h's GaitController: targets from the gait time and the gyrometer.\"\"\"\n\n"
    << "    def __init__(self):\n"
    << "        self.heading = 0.0\n\n"
    << "    def targets(self, t, dt, gyro):\n"
    << "        self.heading += gyro[2] * dt\n"
    << "        turn = min(max(HEADING_GAIN_PER_RAD * self.heading, -0.5), 0.5)\n"
    << "        q = cpg(t, 1.0 + turn, 1.0 - turn)\n"
    << "        if not (BLEND_S <= 0.0 or t >= BLEND_S):\n"
    << "            s = blend_factor(t)\n"
    << "            q = [STANDING[j] + s * (q[j] - STANDING[j]) for j in range(12)]\n"
    << "        s = blend_factor(t)\n"
    << "        for j in (L_ANKLE_PITCH, R_ANKLE_PITCH):\n"
    << "            q[j] += s * ANKLE_PITCH_GYRO_GAIN_S * gyro[1]\n"
    << "        for j in (L_ANKLE_ROLL, R_ANKLE_ROLL):\n"
    << "            q[j] += s * ANKLE_ROLL_GYRO_GAIN_S * gyro[0]\n"
    << "        for j in (L_HIP_ROLL, R_HIP_ROLL):\n"
    << "            q[j] += s * HIP_ROLL_GYRO_GAIN_S * gyro[0]\n"
    << "        return q\n\n\n"
    << MainPreamble(true)
    << "    controller = Controller()\n"
    << "    period = 1.0 / LOOP_RATE_HZ\n"
    << "    start = time.time()\n"
    << "    last = None\n"
    << "    overruns = 0\n"
    << "    q = list(STANDING)\n"
    << "    print(\"walking for %.1f s, the loop at %g Hz\" % (DURATION_S, LOOP_RATE_HZ))\n"
    << "    while True:\n"
    << "        now = time.time()\n"
    << "        t = now - start\n"
    << "        if t >= DURATION_S:\n"
    << "            break\n"
    << "        angles = memory.getListData(ANGLE_KEYS)\n"
    << "        if abs(angles[0]) > 0.5 or abs(angles[1]) > 0.5:\n"
    << "            print(\"the torso tilts past 0.5 rad: stopping\")\n"
    << "            motion.rest()\n"
    << "            return 1\n"
    << "        gyro = memory.getListData(GYRO_KEYS)\n"
    << "        q = controller.targets(t, 0.0 if last is None else now - last, gyro)\n"
    << "        motion.setAngles(NAMES, q, 1.0)\n"
    << "        last = now\n"
    << "        wait = start + (math.floor(t / period) + 1.0) * period - time.time()\n"
    << "        if wait > 0.0:\n"
    << "            time.sleep(wait)\n"
    << "        else:\n"
    << "            overruns += 1\n"
    << "    if overruns:\n"
    << "        print(\"%d loop periods overran: the robot did not hold %g Hz\" % (overruns, LOOP_RATE_HZ))\n"
    << "    print(\"back to standing\")\n"
    << "    motion.angleInterpolation(NAMES, [[a] for a in STANDING], [[max(BLEND_OUT_S, 0.5)]] * len(NAMES), True)\n"
    << "    posture.goToPosture(\"StandInit\", 0.5)\n"
    << "    motion.rest()\n"
    << "    return 0\n\n\n"
    << "if __name__ == \"__main__\":\n"
    << "    raise SystemExit(main())\n";
  return s.str();
}

std::string ToNaoqiScript(const gait::Genome& genome, const JointTimeline& timeline, const ExportOptions& options,
                          const Provenance& p) {
  if (!gait::ClosedLoop(genome)) return ToNaoqiPython(timeline, p);
  FeedbackLoop loop;
  return ToNaoqiFeedbackPython(genome, timeline, options, loop, p);
}

std::string BuildCommit() {
#ifdef EVOGAIT_COMMIT
  return EVOGAIT_COMMIT;
#else
  return "unknown";
#endif
}

}  // namespace evogait::exporter
