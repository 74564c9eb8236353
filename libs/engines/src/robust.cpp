#include "evogait/engines/robust.h"

#include <algorithm>
#include <cmath>

#include "evogait/common/error.h"
#include "evogait/sim/fitness.h"
#include "evogait/sim/trial_json.h"

namespace evogait::sim {

nlohmann::json GenomeEvaluation::ConditionsJson() const { return sim::ConditionsJson(conditions, results); }

GenomeEvaluation EvaluateGenome(const SimModel& model, const gait::Genome& genome, const TrialOptions& options,
                                const RobustOptions& robust) {
  GenomeEvaluation out;
  if (robust.conditions <= 0) {
    out.summary = EvaluateGait(model, genome, options);
    return out;
  }
  Validate(robust.ranges, "robust.ranges");
  out.conditions = SampleConditions(robust.ranges, robust.conditions, options.seed, ConditionStream::kEvolution,
                                    static_cast<int>(model.tree().bodies.size()), options.duration_s,
                                    options.servo.model == ServoModel::kNaoDc);
  std::vector<double> fitness;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < out.conditions.size(); ++i) {
    out.results.push_back(EvaluateGait(model, genome, Apply(options, out.conditions[i])));
    fitness.push_back(out.results.back().fitness);
    if (fitness[i] < fitness[worst]) worst = i;
  }
  out.summary = out.results[worst];
  out.summary.fitness = AggregateFitness(fitness, robust.aggregate, robust.k);
  out.summary.physics_steps = 0;
  out.summary.sim_time_s = 0;
  for (const auto& r : out.results) {
    out.summary.physics_steps += r.physics_steps;
    out.summary.sim_time_s += r.sim_time_s;
  }
  return out;
}

nlohmann::json ValidateGenome(const SimModel& model, const gait::Genome& genome, const TrialOptions& options,
                              const ConditionRanges& ranges, int n, std::uint64_t seed) {
  Validate(ranges, "ranges");
  if (n < 1 || n > 1000) ThrowInvalid("conditions: must be in [1, 1000]");
  const auto conditions = SampleConditions(ranges, n, seed, ConditionStream::kValidation,
                                           static_cast<int>(model.tree().bodies.size()), options.duration_s,
                                           options.servo.model == ServoModel::kNaoDc);
  std::vector<double> speed, lateral, lateral_ratio, slip, slip_ratio, flight, steps, step_length, clearance, cost,
      tilt_margin, height_margin, cop_margin, cop_within;
  int survived = 0;
  nlohmann::json per = nlohmann::json::array();
  for (const auto& c : conditions) {
    const auto r = EvaluateGait(model, genome, Apply(options, c));
    const auto& i = r.indicators;
    survived += i.fell ? 0 : 1;
    // A fallen trial walks at speed 0 for the distribution: it did not get there.
    speed.push_back(i.fell ? 0.0 : i.speed_mps);
    lateral.push_back(i.lateral_deviation_m);
    lateral_ratio.push_back(i.lateral_deviation_m / std::max(std::fabs(i.distance_m), 1e-3));
    slip.push_back(i.foot_slip_mps);
    slip_ratio.push_back(i.foot_slip_mps / std::max(std::fabs(i.speed_mps), 1e-3));
    flight.push_back(i.flight_share);
    steps.push_back(i.step_frequency_hz);
    step_length.push_back(i.step_length_m);
    clearance.push_back(i.swing_clearance_m);
    cop_margin.push_back(i.cop_margin_min_m);
    cop_within.push_back(i.cop_within_share);
    cost.push_back(i.cost_of_transport);
    tilt_margin.push_back(options.fall_tilt_deg - i.max_tilt_deg);
    height_margin.push_back(i.min_torso_height_m - options.fall_torso_height_m);
    per.push_back({{"condition", ToJson(c)}, {"indicators", ToJson(r)}});
  }
  auto dist = [](const std::vector<double>& v) {
    return nlohmann::json{{"median", Quantile(v, 0.5)}, {"p10", Quantile(v, 0.1)}, {"p90", Quantile(v, 0.9)}};
  };
  return {{"conditions", n},
          {"seed", seed},
          {"drawn", DrawnItems(options, ranges)},
          {"survival_rate", static_cast<double>(survived) / n},
          {"speed_mps", dist(speed)},
          {"lateral_deviation_m", dist(lateral)},
          {"lateral_deviation_per_distance", dist(lateral_ratio)},
          {"foot_slip_mps", dist(slip)},
          {"foot_slip_per_speed", dist(slip_ratio)},
          {"flight_share", dist(flight)},
          {"step_frequency_hz", dist(steps)},
          {"step_length_m", dist(step_length)},
          {"swing_clearance_m", dist(clearance)},
          {"cop_margin_min_m", dist(cop_margin)},
          {"cop_within_share", dist(cop_within)},
          {"cost_of_transport", dist(cost)},
          {"tilt_margin_deg", dist(tilt_margin)},
          {"torso_height_margin_m", dist(height_margin)},
          {"nominal", ToJson(EvaluateGait(model, genome, options))},
          {"per_condition", per}};
}

}  // namespace evogait::sim

