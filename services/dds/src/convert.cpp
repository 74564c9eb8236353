#include "evogait/dds/convert.h"

#include <cmath>

#include "evogait/common/json_fields.h"
#include "evogait/dds/fields_cdr.h"
#include "evogait/dds/participant.h"
#include "evogait/gait/cpg.h"
#include "evogait/sim/indicator_table.h"

namespace evogait::dds {

// The genes in their declared order (gait::GeneSpecs), as the generated GaitGenes lays them out.
msg::GaitGenes ToMsg(const gait::Genome& g) {
  msg::GaitGenes m;
  ThroughCdr(
      [&](eprosima::fastcdr::Cdr& out) {
        for (double v : gait::ToVector(g)) out << v;
      },
      [&](eprosima::fastcdr::Cdr& in) { m.deserialize(in); });
  return m;
}

gait::Genome FromMsg(const msg::GaitGenes& m) {
  std::array<double, gait::kGeneCount> v{};
  ThroughCdr([&](eprosima::fastcdr::Cdr& out) { m.serialize(out); },
             [&](eprosima::fastcdr::Cdr& in) {
               for (double& x : v) in >> x;
             });
  return gait::FromVector(v);
}

namespace {

std::vector<msg::Indicator> IndicatorsOf(const sim::TrialResult& r) {
  std::vector<msg::Indicator> values;
  values.reserve(sim::kIndicators.size());
  for (const auto& spec : sim::kIndicators) {
    msg::Indicator i;
    i.name(std::string(spec.name));
    i.value(spec.get(r));
    values.push_back(std::move(i));
  }
  return values;
}

msg::TrialTrajectory ToMsg(const sim::Trajectory& t) {
  msg::TrialTrajectory m;
  m.rate_hz(t.rate_hz);
  m.gait_start_s(t.gait_start_s);
  m.frames().reserve(t.frames.size());
  for (const auto& f : t.frames) {
    msg::TrajectoryFrame x;
    x.t_s(f.t_s);
    for (int k = 0; k < 3; ++k) x.position_m()[k] = f.position_m[k];
    for (int k = 0; k < 4; ++k) x.orientation_wxyz()[k] = f.orientation_wxyz[k];
    x.joint_angles_rad().assign(f.joint_angles_rad.begin(), f.joint_angles_rad.end());
    x.target_rad().assign(f.target_rad.begin(), f.target_rad.end());
    m.frames().push_back(std::move(x));
  }
  return m;
}

sim::Trajectory FromMsg(const msg::TrialTrajectory& m, const std::string& request_id) {
  sim::Trajectory t;
  t.rate_hz = m.rate_hz();
  t.gait_start_s = m.gait_start_s();
  t.frames.reserve(m.frames().size());
  for (const auto& x : m.frames()) {
    if (x.joint_angles_rad().size() != gait::kLegJointCount || x.target_rad().size() != gait::kLegJointCount)
      throw Error(ErrorCode::kUnsupportedVersion, "evaluation result " + request_id + ": a trajectory frame has " +
                                                      std::to_string(x.joint_angles_rad().size()) + " joints, not " +
                                                      std::to_string(gait::kLegJointCount));
    sim::TrajectoryFrame f;
    f.t_s = x.t_s();
    for (int k = 0; k < 3; ++k) f.position_m[k] = x.position_m()[k];
    for (int k = 0; k < 4; ++k) f.orientation_wxyz[k] = x.orientation_wxyz()[k];
    std::copy(x.joint_angles_rad().begin(), x.joint_angles_rad().end(), f.joint_angles_rad.begin());
    std::copy(x.target_rad().begin(), x.target_rad().end(), f.target_rad.begin());
    t.frames.push_back(f);
  }
  return t;
}

msg::TrialCondition ToMsg(const sim::Condition& c) {
  msg::TrialCondition m;
  m.engine(c.engine ? std::string(sim::ToString(*c.engine)) : std::string());
  m.time_step_s(c.time_step_s);
  m.solver_iterations(c.solver_iterations);
  m.foot_friction(c.foot_friction);
  m.servo_gain_scale(c.servo_gain_scale);
  m.body_mass_scale(c.body_mass_scale);
  m.push_impulse_n_s(c.push_impulse_n_s);
  m.push_direction_rad(c.push_direction_rad);
  m.push_time_s(c.push_time_s);
  m.slope_deg(c.slope_deg);
  if (c.actuator) m.actuator().push_back(dds::ToMsg<msg::ActuatorDraw>(*c.actuator));
  return m;
}

sim::Condition FromMsg(const msg::TrialCondition& m, const std::string& request_id) {
  sim::Condition c;
  if (!m.engine().empty()) {
    try {
      c.engine = sim::EngineKindFromString(m.engine(), "condition.engine");
    } catch (const Error& e) {
      throw Error(ErrorCode::kUnsupportedVersion, "evaluation result " + request_id + ": " + e.what());
    }
  }
  c.time_step_s = m.time_step_s();
  c.solver_iterations = m.solver_iterations();
  c.foot_friction = m.foot_friction();
  c.servo_gain_scale = m.servo_gain_scale();
  c.body_mass_scale = m.body_mass_scale();
  c.push_impulse_n_s = m.push_impulse_n_s();
  c.push_direction_rad = m.push_direction_rad();
  c.push_time_s = m.push_time_s();
  c.slope_deg = m.slope_deg();
  if (!m.actuator().empty()) {
    sim::ActuatorDraw d;
    try {
      dds::FromMsg(m.actuator().front(), "condition.actuator", d);
    } catch (const Error& e) {
      throw Error(ErrorCode::kUnsupportedVersion, "evaluation result " + request_id + ": " + e.what());
    }
    c.actuator = d;
  }
  return c;
}

sim::TrialResult IndicatorsFromMsg(const std::vector<msg::Indicator>& indicators, const std::string& request_id);

}  // namespace

msg::TrialOptions ToMsg(const sim::TrialOptions& o) { return dds::ToMsg<msg::TrialOptions>(o); }
msg::RobustOptions ToMsg(const sim::RobustOptions& o) { return dds::ToMsg<msg::RobustOptions>(o); }

void FillRequest(const sim::Job& job, msg::EvaluationRequest& r) {
  r.genes(ToMsg(job.genome));
  r.record(job.record);
  r.options(ToMsg(job.options));
  sim::RobustOptions robust = job.robust;
  if (job.record) robust.conditions = 0;
  r.robust(ToMsg(robust));
}

void FillResult(const sim::JobResult& r, msg::EvaluationResult& m) {
  m.indicators(IndicatorsOf(r.result));
  m.trajectory().clear();
  if (r.trajectory) m.trajectory().push_back(ToMsg(*r.trajectory));
  m.conditions().clear();
  for (std::size_t i = 0; i < r.conditions.size() && i < r.condition_results.size(); ++i) {
    msg::ConditionOutcome c;
    c.condition(ToMsg(r.conditions[i]));
    c.indicators(IndicatorsOf(r.condition_results[i]));
    m.conditions().push_back(std::move(c));
  }
}

sim::TrialResult ResultFromMsg(const msg::EvaluationResult& m) { return IndicatorsFromMsg(m.indicators(), m.request_id()); }

sim::JobResult JobResultFromMsg(const msg::EvaluationResult& m) {
  sim::JobResult r;
  r.result = ResultFromMsg(m);
  if (!m.trajectory().empty()) r.trajectory = FromMsg(m.trajectory().front(), m.request_id());
  for (const auto& c : m.conditions()) {
    r.conditions.push_back(FromMsg(c.condition(), m.request_id()));
    r.condition_results.push_back(IndicatorsFromMsg(c.indicators(), m.request_id()));
  }
  return r;
}

namespace {

sim::TrialResult IndicatorsFromMsg(const std::vector<msg::Indicator>& indicators, const std::string& request_id) {
  sim::TrialResult r;
  std::vector<bool> seen(sim::kIndicators.size(), false);
  for (const auto& i : indicators) {
    const sim::IndicatorSpec* spec = sim::FindIndicator(i.name());
    if (!spec) continue;  // an indicator of a newer worker: ignored
    // A count must be an integer a double holds exactly, a flag 0 or 1: any other value (a
    // count of 1e300 would not even convert) is not what a worker of this version sends.
    const double v = i.value();
    const bool fits = spec->kind == sim::IndicatorKind::kCount  ? std::fabs(v) <= 0x1p53 && v == std::floor(v)
                      : spec->kind == sim::IndicatorKind::kFlag ? v == 0.0 || v == 1.0
                                                                : true;
    if (!fits)
      throw Error(ErrorCode::kUnsupportedVersion, "evaluation result " + request_id + ": indicator " +
                                                      i.name() + " is " + FormatNumber(v) + ", not a " +
                                                      (spec->kind == sim::IndicatorKind::kCount ? "count" : "flag"));
    spec->set(r, v);
    seen[static_cast<std::size_t>(spec - sim::kIndicators.data())] = true;
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (!seen[k])
      throw Error(ErrorCode::kUnsupportedVersion,
                  "evaluation result " + request_id + ": indicator " + std::string(sim::kIndicators[k].name) +
                      " is missing (a worker of another version?)");
  return r;
}

}  // namespace

sim::Job JobFromRequest(const msg::EvaluationRequest& r) {
  if (r.protocol_version() != kProtocolVersion)
    throw Error(ErrorCode::kUnsupportedVersion, "protocol_version: " + std::to_string(r.protocol_version()) +
                                                    " is not supported (expected " +
                                                    std::to_string(kProtocolVersion) + ")");
  sim::Job job;
  job.genome = FromMsg(r.genes());
  gait::Validate(job.genome);
  job.record = r.record();
  FromMsg(r.options(), "trial", job.options);
  sim::Validate(job.options);
  FromMsg(r.robust(), "robust", job.robust);
  sim::Validate(job.robust.ranges, "robust.ranges");
  return job;
}

msg::ErrorCode ToMsg(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return msg::ERROR_INVALID_ARGUMENT;
    case ErrorCode::kNotFound:
      return msg::ERROR_NOT_FOUND;
    case ErrorCode::kFailedPrecondition:
      return msg::ERROR_FAILED_PRECONDITION;
    case ErrorCode::kResourceExhausted:
      return msg::ERROR_RESOURCE_EXHAUSTED;
    case ErrorCode::kUnavailable:
      return msg::ERROR_UNAVAILABLE;
    case ErrorCode::kDeadlineExceeded:
      return msg::ERROR_DEADLINE_EXCEEDED;
    case ErrorCode::kUnsupportedVersion:
      return msg::ERROR_UNSUPPORTED_VERSION;
    case ErrorCode::kInternal:
      return msg::ERROR_INTERNAL;
    case ErrorCode::kUnauthenticated:
      return msg::ERROR_UNAUTHENTICATED;
    case ErrorCode::kMethodNotAllowed:
      return msg::ERROR_METHOD_NOT_ALLOWED;
    case ErrorCode::kUnsupportedMediaType:
      return msg::ERROR_UNSUPPORTED_MEDIA_TYPE;
  }
  return msg::ERROR_INTERNAL;
}

ErrorCode FromMsg(msg::ErrorCode code) {
  switch (code) {
    case msg::ERROR_INVALID_ARGUMENT:
      return ErrorCode::kInvalidArgument;
    case msg::ERROR_NOT_FOUND:
      return ErrorCode::kNotFound;
    case msg::ERROR_FAILED_PRECONDITION:
      return ErrorCode::kFailedPrecondition;
    case msg::ERROR_RESOURCE_EXHAUSTED:
      return ErrorCode::kResourceExhausted;
    case msg::ERROR_UNAVAILABLE:
      return ErrorCode::kUnavailable;
    case msg::ERROR_DEADLINE_EXCEEDED:
      return ErrorCode::kDeadlineExceeded;
    case msg::ERROR_UNSUPPORTED_VERSION:
      return ErrorCode::kUnsupportedVersion;
    case msg::ERROR_UNAUTHENTICATED:
      return ErrorCode::kUnauthenticated;
    case msg::ERROR_METHOD_NOT_ALLOWED:
      return ErrorCode::kMethodNotAllowed;
    case msg::ERROR_UNSUPPORTED_MEDIA_TYPE:
      return ErrorCode::kUnsupportedMediaType;
    case msg::ERROR_NONE:
    case msg::ERROR_INTERNAL:
      break;
  }
  return ErrorCode::kInternal;
}

Error ErrorFromResult(const msg::EvaluationResult& m) {
  return Error(FromMsg(m.error_code()), "worker " + m.worker_id() + ": " + m.error());
}

}  // namespace evogait::dds
