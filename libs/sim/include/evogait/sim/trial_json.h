// JSON forms of trial results and recorded trajectories.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "evogait/sim/trial_result.h"

namespace evogait::sim {

// One key per row of kIndicators (indicator_table.h): flags as booleans, counts as integers.
nlohmann::json ToJson(const TrialResult& r);
// The inverse of ToJson: every indicator must be present with the right type; unknown keys are
// rejected. Throws Error(kInvalidArgument) naming the field under `path`.
TrialResult TrialResultFromJson(const nlohmann::json& j, std::string_view path);
// {"rate_hz", "gait_start_s", "joint_names": [...], "frames": [{"t_s", "position_m": [x,y,z],
//  "orientation_wxyz": [...], "joint_angles_rad": [...]}]}
nlohmann::json ToJson(const Trajectory& t);
// The inverse (throws Error(kInvalidArgument) naming the field).
Trajectory TrajectoryFromJson(const nlohmann::json& j, std::string_view path);

}  // namespace evogait::sim
