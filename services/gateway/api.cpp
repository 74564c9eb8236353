#include "api.h"

// Eigen (through the robot model) before httplib: <resolv.h> defines a macro _res that Eigen uses.
#include "evogait/export/naoqi_export.h"

#include <httplib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <mutex>
#include <atomic>
#include <chrono>
#include <regex>
#include <set>
#include <thread>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/experiment/crosscheck.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/experiment/runner.h"
#include "evogait/sim/agreement.h"
#include "evogait/sim/trial_json.h"
#include "evogait/store/store.h"
#include "http.h"
#include "metrics.h"
#include "evogait/experiment/schema.h"
#include "openapi.h"
#include "query.h"
#include "router.h"
#include "store_pool.h"
#include "views.h"
#include "web_bundle.h"

// The routes of the API and the server around them. Parsing is in query.h, the views in
// views.h, the metrics in metrics.h.
namespace evogait::gateway {
namespace {

using nlohmann::json;

const json kZero = 0.0;  // a feedback gain an open-loop genome's JSON leaves out

constexpr int kMaxListLimit = 500;
constexpr int kMaxEvaluationLimit = 10000;
constexpr int kMaxOffset = 2147483647;

std::vector<std::string_view> StatusNames() {
  std::vector<std::string_view> names;
  for (auto s : store::kExperimentStatuses) names.push_back(store::ToString(s));
  return names;
}

store::ExperimentRow RequireExperiment(const store::Store& s, std::int64_t id) {
  auto row = s.GetExperiment(id);
  if (!row) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " does not exist");
  return *row;
}

}  // namespace

struct Gateway::Impl {
  Impl(GatewayOptions o, Farm& f)
      : options(std::move(o)), farm(f), pool(options.db_path, PoolOptions(options)) {
    // The robot model's joint limits, for exports. A gateway without a model still serves
    // everything else; an export then answers 503.
    if (!options.model_path.empty()) {
      try {
        robot = std::make_unique<robot::RobotModel>(robot::RobotModel::LoadFile(options.model_path));
      } catch (const std::exception& e) {
        robot_error = e.what();
      }
    } else {
      robot_error = "no robot model configured (--model)";
    }
    // The routes, declared (router.h): method, path, query parameters, access, handler.
    auto add = [&](const char* method, const char* path, std::vector<std::string> params, void (Impl::*h)(const Call&, httplib::Response&)) {
      router.Add({method, path, std::move(params), std::string(method) == "GET" ? Access::kPublic : Access::kToken,
                  [this, h](const Call& c, httplib::Response& res) { (this->*h)(c, res); }});
    };
    add("GET", "/experiments", {"status", "limit", "offset"}, &Impl::ListExperiments);
    add("POST", "/experiments", {}, &Impl::SubmitExperiment);
    add("GET", "/experiments/{id}", {}, &Impl::GetExperiment);
    add("DELETE", "/experiments/{id}", {}, &Impl::DeleteExperiment);
    add("POST", "/experiments/{id}/cancel", {}, &Impl::CancelExperiment);
    add("POST", "/experiments/{id}/resume", {}, &Impl::ResumeExperiment);
    add("GET", "/experiments/{id}/series", {"fields", "max_points"}, &Impl::Series);
    add("GET", "/experiments/{id}/generations", {}, &Impl::Generations);
    add("GET", "/experiments/{id}/evaluations",
        {"sort", "order", "fell", "generation", "min_fitness", "limit", "offset", "format"}, &Impl::Evaluations);
    add("GET", "/experiments/{id}/best", {}, &Impl::Best);
    add("GET", "/experiments/{id}/pareto", {"generation"}, &Impl::Pareto);
    add("POST", "/evaluations", {}, &Impl::Evaluate);
    add("GET", "/evaluations/{id}", {}, &Impl::GetEvaluation);
    add("GET", "/evaluations/{id}/export", {"format", "duration_s", "rate_hz"}, &Impl::Export);
    add("GET", "/evaluations/{id}/trajectory", {}, &Impl::TrajectoryOf);
    add("GET", "/robot", {}, &Impl::Robot);
    add("POST", "/evaluations/{id}/crosscheck", {}, &Impl::CrosscheckEvaluation);
    add("GET", "/workers", {}, &Impl::Workers);
    add("GET", "/healthz", {}, &Impl::Healthz);
    add("GET", "/metrics", {}, &Impl::Metrics);
    add("GET", "/openapi.json", {}, &Impl::OpenApi);
    add("GET", "/schema", {}, &Impl::Schema);
  }

  // One of the on-demand simulations (POST /evaluations, a crosscheck, a trajectory replay) in
  // progress: each holds a request thread while the farm runs it, and GET .../trajectory may
  // be asked by anyone, so their number is bounded. Beyond it: 429 with Retry-After.
  class OnDemandSlot {
   public:
    explicit OnDemandSlot(Impl& impl) : impl_(impl) {
      if (impl_.on_demand.fetch_add(1) >= impl_.options.max_on_demand_simulations) {
        impl_.on_demand.fetch_sub(1);
        throw Error(ErrorCode::kResourceExhausted,
                    "on-demand simulations: " + std::to_string(impl_.options.max_on_demand_simulations) +
                        " already running; retry in a moment");
      }
    }
    ~OnDemandSlot() { impl_.on_demand.fetch_sub(1); }
    OnDemandSlot(const OnDemandSlot&) = delete;
    OnDemandSlot& operator=(const OnDemandSlot&) = delete;

   private:
    Impl& impl_;
  };

  static store::OpenOptions PoolOptions(const GatewayOptions& o) {
    store::OpenOptions so;
    so.busy_timeout_s = o.db_busy_timeout_s;
    return so;
  }

  // ---- Dispatch ----

  // The dashboard's files: only those its bundle lists (web_bundle.h); "/" is index.html. Its
  // files are not content-hashed, so browsers revalidate them (Cache-Control: no-cache).
  void ServeWeb(const httplib::Request& req, httplib::Response& res) {
    if (!web.Built())
      throw Error(ErrorCode::kNotFound, "the dashboard is not built here: scripts/demo.sh builds it (web/, npm run build)");
    const auto file = web.Resolve(req.path);
    if (!file) throw Error(ErrorCode::kNotFound, "no such file");
    static const std::map<std::string, std::string> types = {
        {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
        {".css", "text/css; charset=utf-8"},   {".svg", "image/svg+xml"},
        {".png", "image/png"},                 {".json", "application/json"},
        {".map", "application/json"},          {".ico", "image/x-icon"}};
    const auto it = types.find(file->extension().string());
    std::ifstream in(*file, std::ios::binary);
    if (!in) throw Error(ErrorCode::kNotFound, "no such file");
    std::stringstream ss;
    ss << in.rdbuf();
    res.status = 200;
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_content(ss.str(), it != types.end() ? it->second : "application/octet-stream");
  }

  void Dispatch(const httplib::Request& req, httplib::Response& res) {
    try {
      const std::string method = req.method == "HEAD" ? "GET" : req.method;
      if (method == "GET" && req.path.rfind("/api/", 0) != 0) {
        ServeWeb(req, res);
        return;
      }
      std::string allow;
      Router::Match match;
      try {
        match = router.Find(method, req.path, allow);
      } catch (const Error& e) {
        if (e.code() == ErrorCode::kMethodNotAllowed) res.set_header("Allow", allow);
        throw;
      }
      if (match.route->access == Access::kToken) Authorize(req);
      if (method == "POST") RequireJsonContentType(req);
      match.route->handler(router.MakeCall(req, match), res);
    } catch (const Error& e) {
      // Busy (the database, the farm, the on-demand queue): worth a retry in a moment.
      if (e.code() == ErrorCode::kUnavailable || e.code() == ErrorCode::kResourceExhausted)
        res.set_header("Retry-After", "1");
      if (e.code() == ErrorCode::kUnauthenticated) res.set_header("WWW-Authenticate", "Bearer");
      SendError(res, HttpStatus(e.code()), e.what());
    } catch (const std::exception& e) {
      SendError(res, 500, std::string("internal error: ") + e.what());
    } catch (...) {
      SendError(res, 500, "internal error");
    }
  }

  void Authorize(const httplib::Request& req) const {
    if (options.bearer_token.empty()) return;
    const std::string header = req.get_header_value("Authorization");
    const std::string prefix = "bearer ";
    const bool ok = header.size() > prefix.size() &&
                    Lower(header.substr(0, prefix.size())) == prefix &&
                    ConstantTimeEquals(Trim(header.substr(prefix.size())), options.bearer_token);
    if (!ok) throw Error(ErrorCode::kUnauthenticated, "missing or invalid bearer token");
  }

  // Responses httplib produces itself (oversized or malformed requests) get a JSON error body.
  httplib::Server::HandlerResponse OnError(const httplib::Request&, httplib::Response& res) {
    if (MediaType(res.get_header_value("Content-Type")) == kJson)
      return httplib::Server::HandlerResponse::Unhandled;
    std::string message;
    switch (res.status) {
      case 413:
        message = "request body: larger than the limit of " +
                  std::to_string(options.max_body_bytes) + " bytes";
        break;
      case 400:
        message = "malformed HTTP request";
        break;
      case 404:
        message = "not found";
        break;
      default:
        message = "HTTP status " + std::to_string(res.status);
    }
    res.headers.erase("Content-Type");
    res.set_content(Dump({{"error", message}}), kJson);
    return httplib::Server::HandlerResponse::Handled;
  }

  void Count(const httplib::Request& req, const httplib::Response& res) {
    metrics.CountRequest(req.method, router.Label(req.path), res.status);
  }

  // ---- Experiments ----

  void ListExperiments(const Call& call, httplib::Response& res) {
    const QueryParams& q = call.query;
    std::optional<store::ExperimentStatus> status;
    if (q.Get("status")) status = store::ExperimentStatusFromString(q.OneOf("status", StatusNames(), ""));
    const int limit = q.Int("limit", 50, 1, kMaxListLimit);
    const int offset = q.Int("offset", 0, 0, kMaxOffset);
    auto s = pool.Acquire();
    json items = json::array();
    for (const auto& r : s->ListExperiments(status, limit, offset))
      items.push_back(ExperimentBrief(r));
    SendJson(res, 200,
             {{"experiments", items},
              {"total", s->CountExperiments(status)},
              {"limit", limit},
              {"offset", offset}});
  }

  void SubmitExperiment(const Call& call, httplib::Response& res) {
    const httplib::Request& req = call.request;
    const nlohmann::json body = JsonBody(req);
    const experiment::ExperimentConfig config = experiment::ExperimentConfigFromJson(body);
    std::int64_t id = 0;
    {
      auto s = pool.Acquire();
      id = s->CreateExperiment(config.name, config.algorithm, experiment::ToJson(config).dump(),
                               static_cast<std::int64_t>(config.seed),
                               experiment::PlannedEvaluations(config));
    }
    try {
      farm.NotifySubmitted(id);
    } catch (...) {
      // The database is the source of truth; the evolution service will find it by polling.
    }
    const std::string location = "/api/v1/experiments/" + std::to_string(id);
    res.set_header("Location", location);
    nlohmann::json answer = {{"id", id},
                             {"status", store::ToString(store::ExperimentStatus::kQueued)},
                             {"location", location}};
    if (const auto notes = experiment::SubmissionNotes(body, config); !notes.empty())
      answer["notes"] = notes;
    SendJson(res, 201, answer);
  }

  void GetExperiment(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    auto s = pool.Acquire();
    SendJson(res, 200, ExperimentDetail(*s, RequireExperiment(*s, id)));
  }

  void CancelExperiment(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    json body;
    {
      auto s = pool.Acquire();
      // One guarded UPDATE: a run that completes at the same moment cannot undo the cancel,
      // and a cancel never overwrites a final status.
      if (!s->Transition(id, {store::ExperimentStatus::kQueued, store::ExperimentStatus::kRunning},
                         store::ExperimentStatus::kCancelled)) {
        const auto row = RequireExperiment(*s, id);
        throw Error(ErrorCode::kFailedPrecondition, "experiment " + std::to_string(id) + " is already " +
                                 std::string(store::ToString(row.status)));
      }
      body = ExperimentDetail(*s, RequireExperiment(*s, id));
    }
    try {
      farm.NotifyCancelled(id);
    } catch (...) {
      // The evolution service also sees the status when it polls.
    }
    SendJson(res, 200, body);
  }

  // Queues a failed or cancelled experiment again. The evolution service replays its stored
  // evaluations into a fresh optimiser with the same seed and carries on (docs/concepts/optimisers.md).
  void ResumeExperiment(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    json body;
    {
      auto s = pool.Acquire();
      if (!s->Transition(id, {store::ExperimentStatus::kFailed, store::ExperimentStatus::kCancelled},
                         store::ExperimentStatus::kQueued)) {
        const auto row = RequireExperiment(*s, id);
        throw Error(ErrorCode::kFailedPrecondition, "experiment " + std::to_string(id) + " is " + std::string(store::ToString(row.status)) +
                                 ": only failed or cancelled experiments resume");
      }
      body = ExperimentDetail(*s, RequireExperiment(*s, id));
    }
    try {
      farm.NotifySubmitted(id);
    } catch (...) {
      // The evolution service also finds it when it polls.
    }
    SendJson(res, 200, body);
  }

  // Deletes a finished experiment with every row it has; a queued or running one must be
  // cancelled first.
  void DeleteExperiment(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    auto s = pool.Acquire();
    if (!s->DeleteExperiment(id, {store::ExperimentStatus::kCompleted, store::ExperimentStatus::kCancelled,
                                  store::ExperimentStatus::kFailed})) {
      const auto row = RequireExperiment(*s, id);
      throw Error(ErrorCode::kFailedPrecondition, "experiment " + std::to_string(id) + " is " + std::string(store::ToString(row.status)) +
                               ": cancel it before deleting it");
    }
    {
      std::lock_guard<std::mutex> lock(trajectory_mutex);
      trajectories.clear();
    }
    res.status = 204;
  }

  // Columns of chosen fields for every evaluation of an experiment, or an even subsample of
  // them for large experiments (?max_points, default 5000; the best evaluation is always in).
  void Series(const Call& call, httplib::Response& res) {
    const QueryParams& q = call.query;
    const std::int64_t id = call.ids[0];
    const auto fields_text = q.Get("fields").value_or("fitness,speed_mps,lateral_deviation_m");
    std::vector<std::string> fields;
    for (std::size_t start = 0; start <= fields_text.size();) {
      const auto comma = fields_text.find(',', start);
      const auto end = comma == std::string::npos ? fields_text.size() : comma;
      if (end > start) fields.push_back(Trim(fields_text.substr(start, end - start)));
      start = end + 1;
    }
    if (fields.empty() || fields.size() > 32) throw Error(ErrorCode::kInvalidArgument, "fields: name 1 to 32 fields");
    const auto max_points = static_cast<long long>(q.Number("max_points").value_or(5000));
    if (max_points < 10 || max_points > 1000000) throw Error(ErrorCode::kInvalidArgument, "max_points: must be in [10, 1000000]");
    auto s = pool.Acquire();
    RequireExperiment(*s, id);
    const auto total = s->CountEvaluations(id, store::EvaluationQuery{});
    const long long step = std::max(1LL, (total + max_points - 1) / max_points);
    auto rows = s->EvaluationsEvery(id, step);
    const auto best = s->Best(id);
    if (best && std::none_of(rows.begin(), rows.end(), [&](const auto& r) { return r.id == best->id; }))
      rows.push_back(*best);
    json columns = json::object();
    for (const auto& f : fields) columns[f] = json::array();
    json ids = json::array();
    for (const auto& r : rows) {
      const json e = experiment::EvaluationToJson(r);
      ids.push_back(r.id);
      for (const auto& f : fields) {
        const json* v = nullptr;
        if (e.contains(f)) v = &e[f];
        else if (e.contains("indicators") && e["indicators"].contains(f)) v = &e["indicators"][f];
        else if (e.contains("genome") && e["genome"].contains(f)) v = &e["genome"][f];
        else if (gait::FindGene(f)) v = &kZero;  // a feedback gain of an open-loop genome, left out of its JSON
        if (!v) throw Error(ErrorCode::kInvalidArgument, "fields: \"" + f + "\" is not an evaluation field, indicator or gene");
        columns[f].push_back(*v);
      }
    }
    SendJson(res, 200, {{"experiment_id", id}, {"total", total}, {"step", step}, {"count", ids.size()},
                        {"ids", ids}, {"columns", columns}});
  }

  // The objectives, the hypervolume of every generation's front, and one generation's front
  // (the last by default, ?generation=G for another).
  void Pareto(const Call& call, httplib::Response& res) {
    const QueryParams& q = call.query;
    const std::int64_t id = call.ids[0];
    auto s = pool.Acquire();
    const auto row = RequireExperiment(*s, id);
    const auto config = experiment::StoredConfig(row);
    if (config.algorithm != "nsga2")
      throw Error(ErrorCode::kFailedPrecondition, "experiment " + std::to_string(id) + " is not multi-objective (algorithm " +
                                                     config.algorithm + "); its Pareto front needs \"nsga2\"");
    json objectives = json::array();
    for (const auto& o : config.nsga2.objectives)
      objectives.push_back({{"indicator", o.indicator}, {"goal", o.maximise ? "max" : "min"}, {"reference", o.reference}});
    const auto fronts = s->ParetoFronts(id);
    json history = json::array();
    for (const auto& f : fronts) history.push_back({{"generation", f.generation}, {"hypervolume", f.hypervolume}});
    json front = nullptr;
    if (!fronts.empty()) {
      const int wanted = q.Int("generation", fronts.back().generation, 0, 1 << 30);
      const auto it = std::find_if(fronts.begin(), fronts.end(), [&](const store::ParetoRow& f) { return f.generation == wanted; });
      if (it == fronts.end())
        throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " has no front for generation " +
                                              std::to_string(wanted));
      front = {{"generation", it->generation},
               {"hypervolume", it->hypervolume},
               {"members", ParseJson(it->members_json, "pareto front")}};
    }
    SendJson(res, 200, {{"experiment_id", id}, {"objectives", objectives}, {"hypervolume", history}, {"front", front}});
  }

  void Generations(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    auto s = pool.Acquire();
    const auto row = RequireExperiment(*s, id);
    // Generation rows never change once written, so the serialized list is kept per
    // experiment and rebuilt only when a generation was added.
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      auto it = generations_cache.find(id);
      if (it != generations_cache.end() && it->second.first == row.generations_done) {
        res.status = 200;
        res.set_content(it->second.second, kJson);
        return;
      }
    }
    json items = json::array();
    for (const auto& g : s->Generations(id)) items.push_back(GenerationToJson(g));
    const std::string body = Dump({{"generations", items}});
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      if (generations_cache.size() > 64) generations_cache.clear();
      generations_cache[id] = {static_cast<std::int64_t>(items.size()), body};
    }
    res.status = 200;
    res.set_content(body, kJson);
  }

  void Evaluations(const Call& call, httplib::Response& res) {
    const httplib::Request& req = call.request;
    const QueryParams& q = call.query;
    const std::int64_t id = call.ids[0];
    store::EvaluationQuery query;
    query.order_by = q.Get("sort").value_or("id");
    const auto& columns = store::SortColumns();
    if (std::find(columns.begin(), columns.end(), query.order_by) == columns.end()) {
      std::string list;
      for (std::string_view c : columns) list += (list.empty() ? "" : ", ") + std::string(c);
      throw Error(ErrorCode::kInvalidArgument, "sort: unknown column \"" + query.order_by + "\" (one of " + list + ")");
    }
    query.descending = q.OneOf("order", {"asc", "desc"}, "asc") == "desc";
    query.fell = q.Bool("fell");
    if (q.Get("generation"))
      query.generation = q.Int("generation", 0, 0, experiment::kMaxGenerations - 1);
    query.min_fitness = q.Number("min_fitness");
    query.limit = q.Int("limit", 100, 1, kMaxEvaluationLimit);
    query.offset = q.Int("offset", 0, 0, kMaxOffset);
    const std::string accept_default =
        req.get_header_value("Accept").find("text/csv") != std::string::npos ? "csv" : "json";
    const bool csv = q.OneOf("format", {"json", "csv"}, accept_default) == "csv";

    auto s = pool.Acquire();
    const auto experiment = RequireExperiment(*s, id);
    // Unfiltered, the total is the experiment's stored counter: no COUNT(*) over its rows.
    const bool filtered = query.generation || query.fell || query.min_fitness;
    const auto total = filtered ? s->CountEvaluations(id, query) : experiment.evaluations_done;
    const auto rows = s->Evaluations(id, query);
    if (csv) {
      res.status = 200;
      res.set_header("X-Total-Count", std::to_string(total));
      res.set_content(EvaluationsCsv(rows), kCsv);
      return;
    }
    json items = json::array();
    for (const auto& r : rows) items.push_back(experiment::EvaluationToJson(r));
    SendJson(res, 200,
             {{"evaluations", items},
              {"total", total},
              {"limit", query.limit},
              {"offset", query.offset}});
  }

  void Best(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    auto s = pool.Acquire();
    RequireExperiment(*s, id);
    const auto best = s->Best(id);
    if (!best) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(id) + " has no evaluations yet");
    json j = experiment::EvaluationToJson(*best);
    json checks = json::array();
    for (const auto& c : s->Crosschecks(best->id)) checks.push_back(CrosscheckToJson(c));
    j["crosschecks"] = checks;
    SendJson(res, 200, j);
  }

  // ---- Single evaluations and workers ----

  void Evaluate(const Call& call, httplib::Response& res) {
    const httplib::Request& req = call.request;
    const auto [genome, trial, record] = ParseEvaluateRequest(JsonBody(req));

    // The farm's errors (and a worker's refusal, with its own code) map through HttpStatus().
    const OnDemandSlot slot(*this);
    const experiment::EvaluationOutcome out = experiment::EvaluateOne(farm.evaluator(), sim::Job{genome, trial, {}, record});
    json j = {{"indicators", sim::ToJson(out.result)},
              {"engine", sim::ToString(trial.engine)},
              {"fitness", out.result.fitness},
              {"worker", out.worker},
              {"wall_time_s", out.wall_time_s}};
    if (out.trajectory) j["trajectory"] = sim::ToJson(*out.trajectory);
    SendJson(res, 200, j);
  }

  // The trial options a stored evaluation was judged with.
  static sim::TrialOptions StoredTrialOptions(const store::Store& s, const store::EvaluationRow& row) {
    return experiment::TrialOptionsFor(experiment::StoredConfig(RequireExperiment(s, row.experiment_id)),
                                       row.generation, row.individual);
  }

  static json CrosscheckToJson(const store::CrosscheckRow& c) {
    return {{"id", c.id},
            {"evaluation_id", c.evaluation_id},
            {"bullet", ParseJson(c.bullet_json, "crosscheck")},
            {"mujoco", ParseJson(c.mujoco_json, "crosscheck")},
            {"agreement", ParseJson(c.agreement_json, "crosscheck")},
            {"created_at", c.created_at}};
  }

  // One stored evaluation with its crosschecks.
  void GetEvaluation(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    auto s = pool.Acquire();
    const auto row = s->GetEvaluation(id);
    if (!row) throw Error(ErrorCode::kNotFound, "evaluation " + std::to_string(id) + " does not exist");
    json j = experiment::EvaluationToJson(*row);
    j["experiment_id"] = row->experiment_id;
    json checks = json::array();
    for (const auto& c : s->Crosschecks(id)) checks.push_back(CrosscheckToJson(c));
    j["crosschecks"] = checks;
    SendJson(res, 200, j);
  }

  // A stored evaluation judged by both engines on the farm: its genome and trial options (the
  // nominal trial of a robust experiment), once in Bullet and once in MuJoCo, both recorded so
  // that the torso paths can be compared; the result is stored with the evaluation.
  void CrosscheckEvaluation(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    gait::Genome genome;
    sim::TrialOptions trial;
    {
      auto s = pool.Acquire();
      const auto row = s->GetEvaluation(id);
      if (!row) throw Error(ErrorCode::kNotFound, "evaluation " + std::to_string(id) + " does not exist");
      genome = gait::FromVector(row->genes);
      trial = StoredTrialOptions(*s, *row);
    }
    const OnDemandSlot slot(*this);
    const sim::CrosscheckResult c = experiment::Crosscheck(farm.evaluator(), genome, trial);
    auto s = pool.Acquire();
    s->InsertCrosscheck(experiment::CrosscheckRowOf(id, c));
    const auto stored = s->Crosschecks(id);
    const std::string location = "/api/v1/evaluations/" + std::to_string(id);
    res.set_header("Location", location);
    SendJson(res, 201, CrosscheckToJson(stored.back()));
  }

  // A stored evaluation's trial again, recorded (torso pose and leg joints at 50 Hz) on a
  // worker: the trial is deterministic, so its indicators are the stored ones (for a robust
  // evaluation, whose stored indicators are its worst condition's, this is the nominal trial).
  // The recording carries the servo targets the trial commanded. Kept for the gateway's lifetime.
  void TrajectoryOf(const Call& call, httplib::Response& res) {
    const std::int64_t id = call.ids[0];
    {
      std::lock_guard<std::mutex> lock(trajectory_mutex);
      const auto it = trajectories.find(id);
      if (it != trajectories.end()) {
        SendJson(res, 200, it->second);
        return;
      }
    }
    gait::Genome genome;
    sim::TrialOptions trial;
    json stored;
    bool robust = false;
    {
      auto s = pool.Acquire();
      const auto row = s->GetEvaluation(id);
      if (!row) throw Error(ErrorCode::kNotFound, "evaluation " + std::to_string(id) + " does not exist");
      genome = gait::FromVector(row->genes);
      trial = StoredTrialOptions(*s, *row);
      robust = experiment::StoredConfig(RequireExperiment(*s, row->experiment_id)).robust.conditions > 0;
      stored = experiment::EvaluationToJson(*row)["indicators"];
    }
    const OnDemandSlot slot(*this);
    const experiment::EvaluationOutcome run = experiment::EvaluateOne(farm.evaluator(), sim::Job{genome, trial, {}, true});
    if (!run.trajectory) throw Error(ErrorCode::kInternal, "trajectory: the worker returned no trajectory");
    // The worker's recording, with the targets the trial commanded (start noise and the
    // control ticks' hold included).
    const json traj = sim::ToJson(*run.trajectory);
    const json indicators = sim::ToJson(run.result);
    json body = {{"evaluation_id", id},
                 {"engine", sim::ToString(trial.engine)},
                 {"genome", gait::ToJson(genome)},
                 {"trajectory", traj},
                 {"indicators", indicators},
                 {"robust", robust},
                 {"matches_stored", indicators == stored}};
    {
      std::lock_guard<std::mutex> lock(trajectory_mutex);
      if (trajectories.size() >= 64) trajectories.erase(trajectories.begin());
      trajectories[id] = body;
    }
    SendJson(res, 200, body);
  }

  // The robot as the dashboard draws it: every URDF link with its boxes, every joint with its
  // origin, axis and limits, and the posture the trials hold the arms and head in.
  void Robot(const Call&, httplib::Response& res) {
    if (!robot) throw Error(ErrorCode::kUnavailable, "robot: " + robot_error);
    SendJson(res, 200, RobotModelToJson(*robot));
  }

  // A stored evaluation's gait for a real Nao (docs/reference/api.md).
  void Export(const Call& call, httplib::Response& res) {
    const QueryParams& q = call.query;
    const std::int64_t id = call.ids[0];
    const std::string format = q.OneOf("format", {"naoqi-python", "json", "csv"}, "naoqi-python");
    exporter::ExportOptions o;
    if (auto d = q.Number("duration_s")) o.duration_s = *d;
    if (auto r = q.Number("rate_hz")) o.rate_hz = *r;
    if (!robot) throw Error(ErrorCode::kUnavailable, "export: " + robot_error);
    auto s = pool.Acquire();
    const auto row = s->GetEvaluation(id);
    if (!row) throw Error(ErrorCode::kNotFound, "evaluation " + std::to_string(id) + " does not exist");
    const auto experiment = RequireExperiment(*s, row->experiment_id);
    const auto config = experiment::StoredConfig(experiment);
    const sim::TrialOptions trial = experiment::TrialOptionsFor(config, row->generation, row->individual);
    o.blend_s = trial.blend_s;  // the same blend-in as the trial it was judged by
    if (!q.Get("duration_s")) o.duration_s = trial.duration_s;
    const gait::Genome genome = gait::FromVector(row->genes);
    const auto timeline = exporter::ExportTimeline(*robot, genome, o);
    exporter::Provenance p;
    p.genome = gait::ToJson(genome);
    p.source = "evaluation " + std::to_string(id) + " (experiment " + std::to_string(row->experiment_id) + " \"" +
               experiment.name + "\", generation " + std::to_string(row->generation) + ", individual " +
               std::to_string(row->individual) + ")";
    p.seed = trial.seed;
    p.commit = exporter::BuildCommit();
    res.status = 200;
    if (format == "json") {
      res.set_content(Dump(exporter::ToJson(timeline, p)), kJson);
    } else if (format == "csv") {
      res.set_content(exporter::ToCsv(timeline, p), kCsv);
    } else {
      res.set_header("Content-Disposition", "attachment; filename=\"evogait-evaluation-" + std::to_string(id) + ".py\"");
      res.set_content(exporter::ToNaoqiScript(genome, timeline, o, p), "text/x-python");
    }
  }

  void Workers(const Call&, httplib::Response& res) {
    json items = json::array();
    long long capacity = 0;
    for (const auto& w : farm.evaluator().Workers()) {
      items.push_back(WorkerToJson(w));
      capacity += w.capacity;
    }
    SendJson(res, 200, {{"workers", items}, {"capacity", capacity}});
  }

  // ---- Operations ----

  void Healthz(const Call&, httplib::Response& res) {
    try {
      // A fresh connection, so the check covers opening the file, not only a pooled handle.
      const auto s = store::Store::Open(options.db_path);
      SendJson(res, 200,
               {{"status", "ok"}, {"database", "ok"}, {"schema_version", s->SchemaVersion()}});
    } catch (const std::exception& e) {
      SendJson(res, 503,
               {{"error", e.what()}, {"status", "unavailable"}, {"database", "unavailable"}});
    }
  }

  void Metrics(const Call&, httplib::Response& res) {
    std::vector<WorkerInfo> workers;
    try {
      workers = farm.evaluator().Workers();
    } catch (const std::exception&) {
      // Reported as no workers.
    }
    std::string text;
    try {
      auto s = pool.Acquire();
      text = metrics.Scrape(&*s, workers);
    } catch (const std::exception&) {
      text = metrics.Scrape(nullptr, workers);
    }
    res.status = 200;
    res.set_content(text, "text/plain; version=0.0.4");
  }

  void Schema(const Call&, httplib::Response& res) {
    static const std::string document = Dump(experiment::SchemaDocument());
    res.status = 200;
    res.set_content(document, kJson);
  }

  void OpenApi(const Call&, httplib::Response& res) {
    res.status = 200;
    res.set_content(Dump(OpenApiDocument()), kJson);
  }

  GatewayOptions options;
  Farm& farm;
  StorePool pool;
  WebBundle web{options.web_dir};
  std::atomic<int> on_demand{0};  // on-demand simulations in progress (OnDemandSlot)
  Router router;
  gateway::Metrics metrics;
  std::unique_ptr<robot::RobotModel> robot;  // joint limits for exports; null without a model
  std::mutex trajectory_mutex;
  std::map<std::int64_t, json> trajectories;  // GET /evaluations/{id}/trajectory, by evaluation
  std::string robot_error;
  std::mutex cache_mutex;
  std::map<std::int64_t, std::pair<std::int64_t, std::string>> generations_cache;  // id -> (count, body)

  httplib::Server server;
  std::thread thread;
  std::atomic<bool> listen_returned{false};
  bool started = false;
  int bound_port = 0;
};

Gateway::Gateway(GatewayOptions options, Farm& farm)
    : impl_(std::make_unique<Impl>(std::move(options), farm)) {}

Gateway::~Gateway() {
  Stop();
}

void Gateway::Start() {
  Impl& m = *impl_;
  if (m.started) throw Error(ErrorCode::kFailedPrecondition, "gateway: already started");
  if (m.options.port < 0 || m.options.port > 65535) ThrowInvalid("port: must be in [0, 65535]");
  if (m.options.max_body_bytes == 0) ThrowInvalid("max_body_bytes: must be positive");
  if (m.options.threads < 1 || m.options.threads > 4096) ThrowInvalid("threads: must be in [1, 4096]");
  if (m.options.max_on_demand_simulations < 1 || m.options.max_on_demand_simulations > 1024)
    ThrowInvalid("max_on_demand_simulations: must be in [1, 1024]");
  if (!(m.options.db_busy_timeout_s >= 0 && m.options.db_busy_timeout_s <= 3600))
    ThrowInvalid("db_busy_timeout_s: must be in [0, 3600] s");
  for (double t : {m.options.read_timeout_s, m.options.write_timeout_s, m.options.keep_alive_timeout_s})
    if (!(t > 0 && t <= 3600)) ThrowInvalid("timeouts: must be in (0, 3600] s");

  auto& svr = m.server;
  svr.set_payload_max_length(m.options.max_body_bytes);
  // A connection holds one thread while it is read, so clients that open connections and send
  // half a request hold threads until the read timeout. A pool much larger than the expected
  // number of such connections keeps the server answering everyone else, and the timeouts
  // free the threads.
  const int threads = m.options.threads;
  svr.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  auto split = [](double s) {
    const auto sec = static_cast<time_t>(s);
    return std::pair<time_t, time_t>{sec, static_cast<time_t>((s - static_cast<double>(sec)) * 1e6)};
  };
  auto [read_s, read_us] = split(m.options.read_timeout_s);
  svr.set_read_timeout(read_s, read_us);
  auto [write_s, write_us] = split(m.options.write_timeout_s);
  svr.set_write_timeout(write_s, write_us);
  auto [keep_s, keep_us] = split(m.options.keep_alive_timeout_s);
  svr.set_keep_alive_timeout(std::max<time_t>(1, keep_s + (keep_us > 0 ? 1 : 0)));
  // httplib's default sets SO_REUSEPORT, which lets a second server bind the same port and
  // share its connections; SO_REUSEADDR alone allows a quick restart but not that.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  auto dispatch = [&m](const httplib::Request& req, httplib::Response& res) {
    m.Dispatch(req, res);
  };
  svr.Get(".*", dispatch);
  svr.Options(".*", dispatch);
  svr.Post(".*", httplib::Server::Handler(dispatch));
  svr.Put(".*", httplib::Server::Handler(dispatch));
  svr.Patch(".*", httplib::Server::Handler(dispatch));
  svr.Delete(".*", httplib::Server::Handler(dispatch));
  // A request without Content-Length or Transfer-Encoding has no body (RFC 9112 6.3), but
  // httplib would wait for one until the connection closes (e.g. `curl -X POST .../cancel`).
  svr.set_pre_routing_handler([&m](const httplib::Request& req, httplib::Response& res) {
    const bool may_have_body = req.method == "POST" || req.method == "PUT" || req.method == "PATCH";
    if (!may_have_body || req.has_header("Content-Length") || req.has_header("Transfer-Encoding"))
      return httplib::Server::HandlerResponse::Unhandled;
    m.Dispatch(req, res);
    return httplib::Server::HandlerResponse::Handled;
  });
  svr.set_error_handler(httplib::Server::HandlerWithResponse(
      [&m](const httplib::Request& req, httplib::Response& res) { return m.OnError(req, res); }));
  svr.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string message = "internal error";
        try {
          if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          message += std::string(": ") + e.what();
        } catch (...) {
        }
        SendError(res, 500, message);
      });
  svr.set_post_routing_handler(
      [&m](const httplib::Request& req, httplib::Response& res) { m.Count(req, res); });

  int port = m.options.port;
  if (port == 0) {
    port = svr.bind_to_any_port(m.options.bind_address);
  } else if (!svr.bind_to_port(m.options.bind_address, port)) {
    port = -1;
  }
  if (port <= 0)
    throw Error(ErrorCode::kInternal, "gateway: cannot bind " + m.options.bind_address + ":" +
                                          std::to_string(m.options.port));
  m.started = true;
  m.bound_port = port;
  m.thread = std::thread([&m] {
    m.server.listen_after_bind();
    m.listen_returned = true;
  });
  while (!svr.is_running() && !m.listen_returned)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!svr.is_running()) {
    m.thread.join();
    throw Error(ErrorCode::kInternal, "gateway: the server stopped right after binding");
  }
}

std::vector<std::pair<std::string, std::string>> Gateway::Routes() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& r : impl_->router.routes()) out.emplace_back(r.method, impl_->router.prefix() + r.path);
  return out;
}

int Gateway::port() const {
  return impl_->bound_port;
}

void Gateway::Stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  m.server.stop();
  m.thread.join();
}

}  // namespace evogait::gateway
