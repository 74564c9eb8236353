#include "evogait/sim/trial_json.h"

namespace evogait::sim {

nlohmann::json ToJson(const TrialResult& r) {
  const Indicators& i = r.indicators;
  return {{"distance_m", i.distance_m},
          {"speed_mps", i.speed_mps},
          {"lateral_deviation_m", i.lateral_deviation_m},
          {"accumulated_deviation_m", i.accumulated_deviation_m},
          {"fell", i.fell},
          {"fall_time_s", i.fall_time_s},
          {"gait_time_s", i.gait_time_s},
          {"sim_time_s", r.sim_time_s},
          {"max_tilt_deg", i.max_tilt_deg},
          {"min_torso_height_m", i.min_torso_height_m},
          {"physics_steps", r.physics_steps},
          {"foot_slip_mps", i.foot_slip_mps},
          {"flight_share", i.flight_share},
          {"fitness", r.fitness}};
}

nlohmann::json ToJson(const Trajectory& t) {
  nlohmann::json names = nlohmann::json::array();
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j)
    names.push_back(gait::LegJointName(static_cast<gait::LegJoint>(j)));
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : t.frames) {
    frames.push_back({{"t_s", f.t_s},
                      {"position_m", {f.position_m[0], f.position_m[1], f.position_m[2]}},
                      {"orientation_wxyz",
                       {f.orientation_wxyz[0], f.orientation_wxyz[1], f.orientation_wxyz[2],
                        f.orientation_wxyz[3]}},
                      {"joint_angles_rad", f.joint_angles_rad}});
  }
  return {{"rate_hz", t.rate_hz},
          {"gait_start_s", t.gait_start_s},
          {"joint_names", names},
          {"frames", frames}};
}

}  // namespace evogait::sim
