#include "views.h"

#include <algorithm>
#include <cstdio>

#include "evogait/gait/cpg.h"
#include "evogait/sim/indicator_table.h"
#include "evogait/sim/sim_model.h"

namespace evogait::gateway {
namespace {

using nlohmann::json;

// Evaluations per second over the newest minute of stored evaluations.
constexpr double kRateWindowS = 60.0;
// ...of at most this many newest rows (a minute at 30 evaluations/s); a bounded read.
constexpr int kRateMaxRows = 2000;

json NullIfEmpty(const std::string& s) {
  return s.empty() ? json(nullptr) : json(s);
}

json OptionalNumber(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

std::string CsvNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

json ExperimentBrief(const store::ExperimentRow& r) {
  json j = {{"id", r.id},
            {"name", r.name},
            {"algorithm", r.algorithm},
            {"status", store::ToString(r.status)},
            {"created_at", r.created_at},
            {"started_at", NullIfEmpty(r.started_at)},
            {"finished_at", NullIfEmpty(r.finished_at)},
            {"evaluations_done", r.evaluations_done},
            {"evaluations_total", r.evaluations_total},
            {"best_fitness", OptionalNumber(r.best_fitness)}};
  if (!r.error.empty()) j["error"] = r.error;
  return j;
}

json ExperimentDetail(const store::Store& s, const store::ExperimentRow& r) {
  json j = ExperimentBrief(r);
  j.erase("evaluations_done");
  j.erase("evaluations_total");
  j.erase("best_fitness");
  json config = json::parse(r.config_json, nullptr, false);
  if (config.is_discarded()) config = nullptr;
  j["config"] = config;
  const double rate = r.status == store::ExperimentStatus::kRunning
                          ? s.RecentEvaluationRate(r.id, kRateWindowS, kRateMaxRows)
                          : 0.0;
  const long long remaining = std::max<long long>(0, r.evaluations_total - r.evaluations_done);
  json eta = nullptr;
  if (r.status == store::ExperimentStatus::kCompleted || remaining == 0)
    eta = 0.0;
  else if (r.status == store::ExperimentStatus::kRunning && rate > 0)
    eta = static_cast<double>(remaining) / rate;
  json generations = nullptr;
  if (config.is_object() && config.contains("generations") &&
      config["generations"].is_number_integer())
    generations = config["generations"];
  j["progress"] = {{"evaluations_done", r.evaluations_done},
                   {"evaluations_total", r.evaluations_total},
                   {"generation", r.generations_done},
                   {"generations", generations},
                   {"best_fitness", OptionalNumber(r.best_fitness)},
                   {"evaluations_per_s", rate},
                   {"eta_s", eta}};
  return j;
}

json GenerationToJson(const store::GenerationRow& g) {
  return {{"generation", g.generation},     {"best_fitness", g.best_fitness},
          {"mean_fitness", g.mean_fitness}, {"worst_fitness", g.worst_fitness},
          {"diversity", g.diversity},       {"evaluations", g.evaluations},
          {"finished_at", g.finished_at}};
}

json WorkerToJson(const WorkerInfo& w) {
  return {{"worker_id", w.worker_id},
          {"host", w.host},
          {"capacity", w.capacity},
          {"busy", w.busy},
          {"completed", w.completed},
          {"evaluations_per_s", w.evaluations_per_s},
          {"last_seen_s_ago", w.last_seen_s_ago}};
}

namespace {
nlohmann::json PoseToJson(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return {{"xyz", {t.translation().x(), t.translation().y(), t.translation().z()}},
          {"wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}
}  // namespace

nlohmann::json RobotModelToJson(const robot::RobotModel& m) {
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : m.links()) {
    nlohmann::json boxes = nlohmann::json::array();
    for (const auto& c : l.collisions) {
      Eigen::Vector3d size = c.box_size_m;
      if (c.type == robot::ShapeType::kSphere) size = Eigen::Vector3d::Constant(2 * c.radius_m);
      if (c.type == robot::ShapeType::kCylinder) size = Eigen::Vector3d(2 * c.radius_m, 2 * c.radius_m, c.length_m);
      nlohmann::json b = PoseToJson(c.pose);
      b["size_m"] = {size.x(), size.y(), size.z()};
      boxes.push_back(b);
    }
    links.push_back({{"name", l.name}, {"boxes", boxes}});
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : m.joints()) {
    nlohmann::json o = {{"name", j.name},
                        {"type", j.type == robot::JointType::kRevolute ? "revolute" : "fixed"},
                        {"parent", m.links()[static_cast<std::size_t>(j.parent_link)].name},
                        {"child", m.links()[static_cast<std::size_t>(j.child_link)].name},
                        {"origin", PoseToJson(j.origin)},
                        {"axis", {j.axis.x(), j.axis.y(), j.axis.z()}}};
    if (j.type == robot::JointType::kRevolute) {
      o["lower_rad"] = j.lower_rad;
      o["upper_rad"] = j.upper_rad;
    }
    joints.push_back(o);
  }
  nlohmann::json legs = nlohmann::json::array();
  for (std::size_t j = 0; j < gait::kLegJointCount; ++j) legs.push_back(gait::LegJointName(static_cast<gait::LegJoint>(j)));
  return {{"name", m.name()},
          {"root", m.links()[static_cast<std::size_t>(m.root_link())].name},
          {"links", links},
          {"joints", joints},
          {"held_posture_rad", sim::HeldArmPosture()},
          {"neutral_posture_rad", gait::NeutralPosture()},
          {"trajectory_joints", legs}};
}

std::vector<std::string> EvaluationCsvColumns() {
  std::vector<std::string> c = {"id", "experiment_id", "generation", "individual"};
  for (auto g : store::GeneColumns()) c.emplace_back(g);
  for (const auto& spec : sim::kIndicators) c.emplace_back(spec.name);
  for (const char* k : {"wall_time_s", "worker", "created_at"}) c.emplace_back(k);
  return c;
}

std::string EvaluationsCsv(const std::vector<store::EvaluationRow>& rows) {
  std::string out;
  for (const auto& c : EvaluationCsvColumns()) out.append(out.empty() ? "" : ",").append(c);
  out += "\n";
  auto field = [&out](const std::string& s) { out.append(",").append(s); };
  for (const auto& r : rows) {
    out.append(std::to_string(r.id));
    field(std::to_string(r.experiment_id));
    field(std::to_string(r.generation));
    field(std::to_string(r.individual));
    for (double g : r.genes) field(CsvNumber(g));
    for (const auto& spec : sim::kIndicators) {
      const double v = spec.get(r.result);
      field(spec.kind == sim::IndicatorKind::kReal ? CsvNumber(v)
                                                   : std::to_string(static_cast<long long>(v)));
    }
    field(CsvNumber(r.wall_time_s));
    field(CsvText(r.worker));
    field(CsvText(r.created_at));
    out.append("\n");
  }
  return out;
}

}  // namespace evogait::gateway
