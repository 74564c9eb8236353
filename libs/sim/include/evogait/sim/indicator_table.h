// Every indicator of a trial, defined once. Each row names one value of a TrialResult: its
// name (the JSON key, the SQL column, the CSV column, the name on DDS and in the OpenAPI
// schema), its unit, what it means, and how to read and write it. Every form of a result is
// derived from this table:
//   - JSON (ToJson / TrialResultFromJson in trial_json.h),
//   - the database columns (libs/store), one column per row, same name,
//   - the CSV columns of the API,
//   - the DDS result message (a sequence of name/value pairs),
//   - the OpenAPI schema of the indicators.
// Adding an indicator is one row here plus a migration that adds its column.
#pragma once

#include <array>
#include <string_view>

#include "evogait/sim/trial_result.h"

namespace evogait::sim {

enum class IndicatorKind {
  kReal,   // a double
  kFlag,   // a bool; 0 or 1 in SQL, CSV and DDS
  kCount,  // an integer (exact as a double up to 2^53)
};

struct IndicatorSpec {
  std::string_view name;
  std::string_view unit;     // SI unit, or "1" for a dimensionless number
  std::string_view meaning;  // one line, used in the OpenAPI schema and docs
  IndicatorKind kind;
  double (*get)(const TrialResult&);
  void (*set)(TrialResult&, double);
};

#define EVOGAIT_INDICATOR(field_path, kind_value, name_text, unit_text, meaning_text)           \
  IndicatorSpec {                                                                               \
    name_text, unit_text, meaning_text, kind_value,                                             \
        [](const TrialResult& r) { return static_cast<double>(r.field_path); },                 \
        [](TrialResult& r, double v) { r.field_path = static_cast<decltype(r.field_path)>(v); } \
  }

inline constexpr std::array kIndicators = {
    EVOGAIT_INDICATOR(indicators.distance_m, IndicatorKind::kReal, "distance_m", "m",
                      "distance walked along +x from the gait start (negative: backwards)"),
    EVOGAIT_INDICATOR(indicators.speed_mps, IndicatorKind::kReal, "speed_mps", "m/s",
                      "distance_m over the gait time actually run"),
    EVOGAIT_INDICATOR(indicators.lateral_deviation_m, IndicatorKind::kReal, "lateral_deviation_m",
                      "m", "final sideways deviation from the straight line (lineality)"),
    EVOGAIT_INDICATOR(indicators.accumulated_deviation_m, IndicatorKind::kReal,
                      "accumulated_deviation_m", "m",
                      "time-mean sideways deviation along the walk (stability)"),
    EVOGAIT_INDICATOR(indicators.fell, IndicatorKind::kFlag, "fell", "1",
                      "whether the torso dropped too low or tilted too far"),
    EVOGAIT_INDICATOR(indicators.fall_time_s, IndicatorKind::kReal, "fall_time_s", "s",
                      "gait time of the fall; -1 when the robot did not fall"),
    EVOGAIT_INDICATOR(indicators.gait_time_s, IndicatorKind::kReal, "gait_time_s", "s",
                      "gait time actually run (up to the fall)"),
    EVOGAIT_INDICATOR(sim_time_s, IndicatorKind::kReal, "sim_time_s", "s",
                      "simulated time including the settle phase"),
    EVOGAIT_INDICATOR(indicators.max_tilt_deg, IndicatorKind::kReal, "max_tilt_deg", "deg",
                      "largest tilt of the torso from the vertical"),
    EVOGAIT_INDICATOR(indicators.min_torso_height_m, IndicatorKind::kReal, "min_torso_height_m",
                      "m", "lowest height of the torso frame"),
    EVOGAIT_INDICATOR(physics_steps, IndicatorKind::kCount, "physics_steps", "1",
                      "physics steps simulated (all conditions of a robust evaluation)"),
    EVOGAIT_INDICATOR(indicators.foot_slip_mps, IndicatorKind::kReal, "foot_slip_mps", "m/s",
                      "mean horizontal speed of the soles while they touch the ground"),
    EVOGAIT_INDICATOR(indicators.flight_share, IndicatorKind::kReal, "flight_share", "1",
                      "share of the gait time with neither sole on the ground"),
    EVOGAIT_INDICATOR(indicators.step_frequency_hz, IndicatorKind::kReal, "step_frequency_hz", "Hz",
                      "touchdowns of a sole that had lifted clear (5 mm) per second of gait"),
    EVOGAIT_INDICATOR(indicators.step_length_m, IndicatorKind::kReal, "step_length_m", "m",
                      "distance_m per step; 0 when no foot lifted clear"),
    EVOGAIT_INDICATOR(indicators.swing_clearance_m, IndicatorKind::kReal, "swing_clearance_m", "m",
                      "median over the steps of the swing sole's highest lift; 0 without steps"),
    EVOGAIT_INDICATOR(indicators.cop_margin_min_m, IndicatorKind::kReal, "cop_margin_min_m", "m",
                      "least distance of the centre of pressure inside the support polygon while on the ground"),
    EVOGAIT_INDICATOR(indicators.cop_within_share, IndicatorKind::kReal, "cop_within_share", "1",
                      "share of the time on the ground with the centre of pressure at least 5 mm inside"),
    EVOGAIT_INDICATOR(indicators.mechanical_work_j, IndicatorKind::kReal, "mechanical_work_j", "J",
                      "positive work of the joint motors over the gait"),
    EVOGAIT_INDICATOR(indicators.cost_of_transport, IndicatorKind::kReal, "cost_of_transport", "1",
                      "mechanical_work_j / (weight x max(distance_m, 1 cm))"),
    EVOGAIT_INDICATOR(fitness, IndicatorKind::kReal, "fitness", "1",
                      "the trial's fitness under the experiment's fitness options"),
};

#undef EVOGAIT_INDICATOR

// The row named `name`, or nullptr.
const IndicatorSpec* FindIndicator(std::string_view name);

}  // namespace evogait::sim
