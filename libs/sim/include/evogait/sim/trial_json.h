// JSON forms of trial results and recorded trajectories.
#pragma once

#include <nlohmann/json.hpp>

#include "evogait/sim/trial.h"

namespace evogait::sim {

// {"distance_m", "speed_mps", "lateral_deviation_m", "accumulated_deviation_m", "fell",
//  "fall_time_s", "gait_time_s", "sim_time_s", "max_tilt_deg", "min_torso_height_m",
//  "physics_steps", "fitness"}
nlohmann::json ToJson(const TrialResult& r);
// {"rate_hz", "gait_start_s", "joint_names": [...], "frames": [{"t_s", "position_m": [x,y,z],
//  "orientation_wxyz": [...], "joint_angles_rad": [...]}]}
nlohmann::json ToJson(const Trajectory& t);

}  // namespace evogait::sim
