#include "evogait/robot/nao_motors.h"

#include <array>
#include <numbers>
#include <utility>

namespace evogait::robot {

double JointDrive::NoLoadSpeedRadPerS() const {
  return motor.no_load_speed_rpm * 2.0 * std::numbers::pi / 60.0 / reduction_ratio;
}

double JointDrive::StallTorqueNm() const { return motor.stall_torque_mn_m * 1e-3 * reduction_ratio; }

double JointDrive::ReflectedInertiaKgM2() const {
  return motor.rotor_inertia_kg_m2 * reduction_ratio * reduction_ratio;
}

std::optional<JointDrive> NaoJointDrive(std::string_view joint_name) {
  // Joint names without the L/R prefix (Head* have none).
  static constexpr std::array<std::pair<std::string_view, JointDrive>, 14> kDrives = {{
      {"HeadYaw", {kReMax17, 150.27}},
      {"HeadPitch", {kReMax17, 173.22}},
      {"ShoulderPitch", {kReMax17, 150.27}},
      {"ShoulderRoll", {kReMax17, 173.22}},
      {"ElbowYaw", {kReMax17, 150.27}},
      {"ElbowRoll", {kReMax17, 173.22}},
      {"WristYaw", {kReMax17, 50.61}},
      {"Hand", {kReMax17, 36.24}},
      {"HipYawPitch", {kReMax24, 201.3}},
      {"HipRoll", {kReMax24, 201.3}},
      {"HipPitch", {kReMax24, 130.85}},
      {"KneePitch", {kReMax24, 130.85}},
      {"AnklePitch", {kReMax24, 130.85}},
      {"AnkleRoll", {kReMax24, 201.3}},
  }};
  std::string_view base = joint_name;
  if (!base.starts_with("Head") && (base.starts_with('L') || base.starts_with('R'))) base.remove_prefix(1);
  for (const auto& [name, drive] : kDrives)
    if (name == base) return drive;
  return std::nullopt;
}

}  // namespace evogait::robot
