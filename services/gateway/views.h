// The gateway's JSON and CSV views of stored rows. Field names are pinned by a golden file in
// the tests (tests/gateway/golden/); indicator fields come from sim::kIndicators.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evogait/robot/robot_model.h"
#include "evogait/store/store.h"
#include "farm.h"

namespace evogait::gateway {

// The fields every view of an experiment has.
nlohmann::json ExperimentBrief(const store::ExperimentRow& r);
// One experiment with its configuration and progress (rate and ETA from the stored rows).
nlohmann::json ExperimentDetail(const store::Store& s, const store::ExperimentRow& r);
nlohmann::json GenerationToJson(const store::GenerationRow& g);
nlohmann::json WorkerToJson(const WorkerInfo& w);

// The robot as the dashboard draws it (GET /robot): links with their boxes, joints with origin
// (xyz, quaternion wxyz), axis and limits, the trials' held posture of arms and head, and the
// order of the leg joints in trajectories.
nlohmann::json RobotModelToJson(const robot::RobotModel& m);

// The CSV header line's columns: identity, genes, every indicator, bookkeeping.
std::vector<std::string> EvaluationCsvColumns();
// Header and one line per row; numbers at full precision.
std::string EvaluationsCsv(const std::vector<store::EvaluationRow>& rows);

}  // namespace evogait::gateway
