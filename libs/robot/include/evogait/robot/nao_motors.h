// The Nao H25's joint motors: which DC motor and gear reduction drives each joint, with the
// manufacturer's motor figures. Pure data, the source of the torque-speed limit of every servo
// (sim/servo.h) and of the table in docs/concepts/actuators.md.
//
// Source: Aldebaran, "H25 - Motors - V3.2" and "T2 - Motors - V3.3" (the V4/V5 page is not
// public). The URDF of the V5 (ros-naoqi nao_robot) uses exactly these motors' no-load speeds
// divided by these ratios as its joint velocity limits (4.16174 = 8000 rpm / 201.3,
// 6.40239 = 8000 rpm / 130.85, 7.19407 = 11900 rpm / 173.22), so they are the V5's motors too.
#pragma once

#include <optional>
#include <string_view>

namespace evogait::robot {

struct DcMotor {
  std::string_view model;      // e.g. "Maxon RE-Max 24"
  double no_load_speed_rpm;    // at the nominal supply voltage
  double stall_torque_mn_m;    // at the nominal supply voltage
  double nominal_torque_mn_m;  // continuous (thermal) torque
  // Rotor plus first gear stage, motor side (docs/notes/actuator-sources.md §1b: the RE-max 17's
  // from a worked exercise, the RE-max 24's an estimate).
  double rotor_inertia_kg_m2;
};

struct JointDrive {
  DcMotor motor;
  double reduction_ratio;  // motor turns per joint turn
  // The joint side of the motor, through an ideal gearbox (efficiency 1).
  double NoLoadSpeedRadPerS() const;
  double StallTorqueNm() const;
  // The rotor's inertia seen at the joint: N² J.
  double ReflectedInertiaKgM2() const;
};

inline constexpr DcMotor kReMax24{"Maxon RE-Max 24", 8000.0, 59.5, 12.3, 4.0e-7};
inline constexpr DcMotor kReMax17{"Maxon RE-Max 17", 11900.0, 15.1, 3.4, 0.87e-7};

// The drive of a joint by its URDF name, or nullopt for a joint without a motor.
std::optional<JointDrive> NaoJointDrive(std::string_view joint_name);

}  // namespace evogait::robot
