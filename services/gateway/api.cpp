#include "api.h"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/experiment/runner.h"
#include "evogait/sim/trial_json.h"
#include "evogait/store/store.h"
#include "openapi.h"

namespace evogait::gateway {
namespace {

using nlohmann::json;

constexpr const char* kJson = "application/json";
constexpr const char* kCsv = "text/csv";
constexpr const char* kPrometheus = "text/plain; version=0.0.4";
constexpr int kMaxListLimit = 500;
constexpr int kMaxEvaluationLimit = 10000;
constexpr int kMaxOffset = 2147483647;
constexpr double kRateWindowS = 60.0;
constexpr const char* kStatuses[] = {"queued", "running", "completed", "cancelled", "failed"};
constexpr std::string_view kSortColumns[] = {"id",
                                             "fitness",
                                             "speed_mps",
                                             "distance_m",
                                             "lateral_deviation_m",
                                             "accumulated_deviation_m",
                                             "generation",
                                             "wall_time_s"};

// A response with a status other than 200 and an error message, thrown by the handlers.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

int StatusOf(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return 400;
    case ErrorCode::kNotFound:
      return 404;
    case ErrorCode::kFailedPrecondition:
      return 409;
    case ErrorCode::kResourceExhausted:
      return 429;
    case ErrorCode::kInternal:
      return 500;
  }
  return 500;
}

// Never throws on invalid UTF-8 (a query parameter echoed in a message may contain any byte).
std::string Dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

void SendJson(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(Dump(body), kJson);
}

void SendError(httplib::Response& res, int status, const std::string& message) {
  SendJson(res, status, {{"error", message}});
}

// Database connections for the request threads: one Store per thread at a time, kept for reuse.
class StorePool {
 public:
  explicit StorePool(std::string path) : path_(std::move(path)) {}

  class Lease {
   public:
    Lease(StorePool& pool, std::unique_ptr<store::Store> s) : pool_(pool), store_(std::move(s)) {}
    ~Lease() { pool_.Return(std::move(store_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    store::Store& operator*() const { return *store_; }
    store::Store* operator->() const { return store_.get(); }

   private:
    StorePool& pool_;
    std::unique_ptr<store::Store> store_;
  };

  Lease Acquire() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        auto s = std::move(idle_.back());
        idle_.pop_back();
        return Lease(*this, std::move(s));
      }
    }
    return Lease(*this, store::Store::Open(path_));
  }

 private:
  static constexpr std::size_t kMaxIdle = 8;
  void Return(std::unique_ptr<store::Store> s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (s && idle_.size() < kMaxIdle) idle_.push_back(std::move(s));
  }

  std::string path_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<store::Store>> idle_;
};

// ---- Request parsing ----------------------------------------------------------------------

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The media type of a header value, lower case, without parameters.
std::string MediaType(const std::string& header) {
  return Lower(Trim(header.substr(0, header.find(';'))));
}

std::optional<long long> ParseInt(const std::string& s) {
  long long v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> ParseDouble(const std::string& s) {
  double v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The query string of one route: only the named parameters, each at most once.
class QueryParams {
 public:
  QueryParams(const httplib::Request& req, std::initializer_list<std::string_view> allowed) {
    for (const auto& [key, value] : req.params) {
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        throw HttpError(400, key + ": unknown query parameter");
      if (!values_.emplace(key, value).second) throw HttpError(400, key + ": given more than once");
    }
  }

  std::optional<std::string> Get(const std::string& key) const {
    auto it = values_.find(key);
    if (it == values_.end()) return std::nullopt;
    return it->second;
  }

  int Int(const std::string& key, int fallback, int lo, int hi) const {
    auto s = Get(key);
    if (!s) return fallback;
    auto v = ParseInt(*s);
    if (!v || *v < lo || *v > hi)
      throw HttpError(400, key + ": must be an integer in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
    return static_cast<int>(*v);
  }

  std::optional<double> Number(const std::string& key) const {
    auto s = Get(key);
    if (!s) return std::nullopt;
    auto v = ParseDouble(*s);
    if (!v) throw HttpError(400, key + ": must be a finite number");
    return v;
  }

  std::optional<bool> Bool(const std::string& key) const {
    auto s = Get(key);
    if (!s) return std::nullopt;
    if (*s == "true" || *s == "1") return true;
    if (*s == "false" || *s == "0") return false;
    throw HttpError(400, key + ": must be true or false");
  }

  // One of `choices`, or `fallback` when absent.
  std::string OneOf(const std::string& key, std::initializer_list<const char*> choices,
                    const std::string& fallback) const {
    auto s = Get(key);
    if (!s) return fallback;
    for (const char* c : choices)
      if (*s == c) return *s;
    std::string list;
    for (const char* c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
    throw HttpError(400, key + ": must be one of " + list);
  }

 private:
  std::map<std::string, std::string> values_;
};

std::int64_t ParseId(const std::string& text) {
  const bool digits =
      !text.empty() && text.size() <= 18 &&
      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) throw HttpError(400, "id: \"" + text + "\" is not a positive integer");
  return *ParseInt(text);
}

// A POST body is JSON: its Content-Type is application/json or absent. (Checked before the
// query parameters: httplib parses a form-encoded body into them.)
void RequireJsonContentType(const httplib::Request& req) {
  if (req.body.empty() || !req.has_header("Content-Type")) return;
  const std::string type = MediaType(req.get_header_value("Content-Type"));
  if (type != "application/json")
    throw HttpError(415, "Content-Type: \"" + type + "\" is not supported; send application/json");
}

// The JSON document in the body of a POST.
json JsonBody(const httplib::Request& req) {
  RequireJsonContentType(req);
  if (Trim(req.body).empty()) throw HttpError(400, "request body: expected a JSON document");
  return ParseJson(req.body, "request body");
}

// ---- Time stamps and progress -------------------------------------------------------------


// Evaluations per second over the newest minute of stored evaluations: the evaluations created
// within kRateWindowS of the newest one, (count - 1) intervals over the time they span.
// 0 when fewer than two evaluations are in that window.
double RecentRate(const store::Store& s, std::int64_t id) {
  return s.RecentEvaluationRate(id, kRateWindowS, 10000);
}

json NullIfEmpty(const std::string& s) {
  return s.empty() ? json(nullptr) : json(s);
}

json OptionalNumber(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

// The fields every view of an experiment has.
json ExperimentBrief(const store::ExperimentRow& r) {
  json j = {{"id", r.id},
            {"name", r.name},
            {"algorithm", r.algorithm},
            {"status", r.status},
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
  const double rate = RecentRate(s, r.id);
  const long long remaining = std::max<long long>(0, r.evaluations_total - r.evaluations_done);
  json eta = nullptr;
  if (r.status == "completed" || remaining == 0)
    eta = 0.0;
  else if (r.status == "running" && rate > 0)
    eta = static_cast<double>(remaining) / rate;
  json generations = nullptr;
  if (config.is_object() && config.contains("generations") &&
      config["generations"].is_number_integer())
    generations = config["generations"];
  j["progress"] = {{"evaluations_done", r.evaluations_done},
                   {"evaluations_total", r.evaluations_total},
                   {"generation", s.Generations(r.id).size()},
                   {"generations", generations},
                   {"best_fitness", OptionalNumber(r.best_fitness)},
                   {"evaluations_per_s", rate},
                   {"eta_s", eta}};
  return j;
}

store::ExperimentRow RequireExperiment(const store::Store& s, std::int64_t id) {
  auto row = s.GetExperiment(id);
  if (!row) throw HttpError(404, "experiment " + std::to_string(id) + " does not exist");
  return *row;
}

// ---- CSV ----------------------------------------------------------------------------------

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

std::string EvaluationsCsv(const std::vector<store::EvaluationRow>& rows) {
  std::string out = "id,experiment_id,generation,individual";
  for (auto g : store::GeneColumns()) out.append(",").append(g);
  out +=
      ",distance_m,speed_mps,lateral_deviation_m,accumulated_deviation_m,fell,fall_time_s,"
      "gait_time_s,max_tilt_deg,min_torso_height_m,fitness,sim_time_s,wall_time_s,worker,created_"
      "at\n";
  auto field = [&out](const std::string& s) { out.append(",").append(s); };
  for (const auto& r : rows) {
    out.append(std::to_string(r.id));
    field(std::to_string(r.experiment_id));
    field(std::to_string(r.generation));
    field(std::to_string(r.individual));
    for (double g : r.genes) field(CsvNumber(g));
    for (double v : {r.distance_m, r.speed_mps, r.lateral_deviation_m, r.accumulated_deviation_m})
      field(CsvNumber(v));
    field(r.fell ? "1" : "0");
    for (double v : {r.fall_time_s, r.gait_time_s, r.max_tilt_deg, r.min_torso_height_m, r.fitness,
                     r.sim_time_s, r.wall_time_s})
      field(CsvNumber(v));
    field(CsvText(r.worker));
    field(CsvText(r.created_at));
    out.append("\n");
  }
  return out;
}

// ---- Metrics ------------------------------------------------------------------------------

std::string LabelValue(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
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

bool ConstantTimeEquals(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

}  // namespace

struct Gateway::Impl {
  using Args = std::vector<std::string>;  // the route's captured path segments
  using Handler = void (Impl::*)(const httplib::Request&, httplib::Response&, const Args&);

  struct Route {
    std::string method;
    std::regex pattern;
    std::string label;  // the path template, as in the OpenAPI document
    bool mutating;
    Handler handler;
  };

  Impl(GatewayOptions o, Farm& f) : options(std::move(o)), farm(f), pool(options.db_path) {
    const std::string id = "([^/]+)";
    auto add = [&](const char* method, const std::string& regex, const char* label, Handler h) {
      routes.push_back({method, std::regex("/api/v1" + regex), std::string("/api/v1") + label,
                        std::string(method) == "POST", h});
    };
    add("GET", "/experiments", "/experiments", &Impl::ListExperiments);
    add("POST", "/experiments", "/experiments", &Impl::SubmitExperiment);
    add("GET", "/experiments/" + id, "/experiments/{id}", &Impl::GetExperiment);
    add("POST", "/experiments/" + id + "/cancel", "/experiments/{id}/cancel",
        &Impl::CancelExperiment);
    add("GET", "/experiments/" + id + "/generations", "/experiments/{id}/generations",
        &Impl::Generations);
    add("GET", "/experiments/" + id + "/evaluations", "/experiments/{id}/evaluations",
        &Impl::Evaluations);
    add("GET", "/experiments/" + id + "/best", "/experiments/{id}/best", &Impl::Best);
    add("POST", "/evaluations", "/evaluations", &Impl::Evaluate);
    add("GET", "/workers", "/workers", &Impl::Workers);
    add("GET", "/healthz", "/healthz", &Impl::Healthz);
    add("GET", "/metrics", "/metrics", &Impl::Metrics);
    add("GET", "/openapi\\.json", "/openapi.json", &Impl::OpenApi);
  }

  // ---- Dispatch ----

  std::string RouteLabel(const std::string& path) const {
    for (const auto& r : routes)
      if (std::regex_match(path, r.pattern)) return r.label;
    return "unmatched";
  }

  void Dispatch(const httplib::Request& req, httplib::Response& res) {
    try {
      const std::string method = req.method == "HEAD" ? "GET" : req.method;
      std::set<std::string> allowed;
      for (const auto& r : routes) {
        std::smatch m;
        if (!std::regex_match(req.path, m, r.pattern)) continue;
        allowed.insert(r.method);
        if (r.method != method) continue;
        if (r.mutating) {
          Authorize(req);
          RequireJsonContentType(req);
        }
        Args args;
        for (std::size_t i = 1; i < m.size(); ++i) args.push_back(m[i].str());
        (this->*r.handler)(req, res, args);
        return;
      }
      if (allowed.empty()) throw HttpError(404, "no route " + req.method + " " + req.path);
      std::string allow;
      for (const auto& a : allowed) allow += (allow.empty() ? "" : ", ") + a;
      res.set_header("Allow", allow);
      throw HttpError(405, "method " + req.method + " not allowed on " + req.path +
                               " (allowed: " + allow + ")");
    } catch (const HttpError& e) {
      if (e.status() == 401) res.set_header("WWW-Authenticate", "Bearer");
      SendError(res, e.status(), e.what());
    } catch (const Error& e) {
      SendError(res, StatusOf(e.code()), e.what());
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
    if (!ok) throw HttpError(401, "missing or invalid bearer token");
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
    const std::string label = RouteLabel(req.path);
    std::lock_guard<std::mutex> lock(metrics_mutex);
    ++requests[{req.method, label, res.status}];
  }

  // ---- Experiments ----

  void ListExperiments(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {"status", "limit", "offset"});
    std::string status = q.Get("status").value_or("");
    if (!status.empty())
      status = q.OneOf("status", {"queued", "running", "completed", "cancelled", "failed"}, "");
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

  void SubmitExperiment(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {});
    const experiment::ExperimentConfig config = experiment::ExperimentConfigFromJson(JsonBody(req));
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
    SendJson(res, 201, {{"id", id}, {"status", "queued"}, {"location", location}});
  }

  void GetExperiment(const httplib::Request& req, httplib::Response& res, const Args& args) {
    const QueryParams q(req, {});
    const std::int64_t id = ParseId(args[0]);
    auto s = pool.Acquire();
    SendJson(res, 200, ExperimentDetail(*s, RequireExperiment(*s, id)));
  }

  void CancelExperiment(const httplib::Request& req, httplib::Response& res, const Args& args) {
    const QueryParams q(req, {});
    const std::int64_t id = ParseId(args[0]);
    json body;
    {
      auto s = pool.Acquire();
      const auto row = RequireExperiment(*s, id);
      if (row.status != "queued" && row.status != "running")
        throw HttpError(409, "experiment " + std::to_string(id) + " is already " + row.status);
      s->SetStatus(id, "cancelled");
      body = ExperimentDetail(*s, RequireExperiment(*s, id));
    }
    try {
      farm.NotifyCancelled(id);
    } catch (...) {
      // The evolution service also sees the status when it polls.
    }
    SendJson(res, 200, body);
  }

  void Generations(const httplib::Request& req, httplib::Response& res, const Args& args) {
    const QueryParams q(req, {});
    const std::int64_t id = ParseId(args[0]);
    auto s = pool.Acquire();
    RequireExperiment(*s, id);
    json items = json::array();
    for (const auto& g : s->Generations(id)) {
      items.push_back({{"generation", g.generation},
                       {"best_fitness", g.best_fitness},
                       {"mean_fitness", g.mean_fitness},
                       {"worst_fitness", g.worst_fitness},
                       {"diversity", g.diversity},
                       {"evaluations", g.evaluations},
                       {"finished_at", g.finished_at}});
    }
    SendJson(res, 200, {{"generations", items}});
  }

  void Evaluations(const httplib::Request& req, httplib::Response& res, const Args& args) {
    const QueryParams q(
        req, {"sort", "order", "fell", "generation", "min_fitness", "limit", "offset", "format"});
    const std::int64_t id = ParseId(args[0]);
    store::EvaluationQuery query;
    query.order_by = q.Get("sort").value_or("id");
    const auto& columns = kSortColumns;
    if (std::find(std::begin(columns), std::end(columns), query.order_by) == std::end(columns)) {
      std::string list;
      for (std::string_view c : columns) list += (list.empty() ? "" : ", ") + std::string(c);
      throw HttpError(400, "sort: unknown column \"" + query.order_by + "\" (one of " + list + ")");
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
    RequireExperiment(*s, id);
    const auto total = s->CountEvaluations(id, query);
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

  void Best(const httplib::Request& req, httplib::Response& res, const Args& args) {
    const QueryParams q(req, {});
    const std::int64_t id = ParseId(args[0]);
    auto s = pool.Acquire();
    RequireExperiment(*s, id);
    const auto best = s->Best(id);
    if (!best) throw HttpError(404, "experiment " + std::to_string(id) + " has no evaluations yet");
    SendJson(res, 200, experiment::EvaluationToJson(*best));
  }

  // ---- Single evaluations and workers ----

  void Evaluate(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {});
    const json body = JsonBody(req);
    RequireObjectWithKeys(body, "", {"genome", "trial", "record"});
    if (!body.contains("genome")) ThrowInvalid("genome: missing field");
    const gait::Genome genome = gait::GenomeFromJson(body["genome"], "genome");
    sim::TrialOptions trial;
    if (body.contains("trial")) trial = sim::TrialOptionsFromJson(body["trial"], "trial");
    if (trial.duration_s > experiment::kMaxTrialDurationS)
      ThrowInvalid("trial.duration_s: at most " +
                   std::to_string(static_cast<int>(experiment::kMaxTrialDurationS)) +
                   " s per trial");
    bool record = false;
    ReadOptionalBool(body, "record", "", record);

    FarmEvaluation out;
    try {
      out = farm.Evaluate(genome, trial, record, options.evaluation_timeout_s);
    } catch (const Error& e) {
      switch (e.code()) {
        case ErrorCode::kFailedPrecondition:
          throw HttpError(503, e.what());
        case ErrorCode::kResourceExhausted:
          throw HttpError(504, e.what());
        case ErrorCode::kInvalidArgument:
          throw HttpError(400, e.what());
        default:
          throw HttpError(500, e.what());
      }
    }
    json j = {{"indicators", sim::ToJson(out.result)},
              {"fitness", out.result.fitness},
              {"worker", out.worker},
              {"wall_time_s", out.wall_time_s}};
    if (out.trajectory) j["trajectory"] = *out.trajectory;
    SendJson(res, 200, j);
  }

  void Workers(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {});
    json items = json::array();
    long long capacity = 0;
    for (const auto& w : farm.Workers()) {
      items.push_back(WorkerToJson(w));
      capacity += w.capacity;
    }
    SendJson(res, 200, {{"workers", items}, {"capacity", capacity}});
  }

  // ---- Operations ----

  void Healthz(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {});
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

  void Metrics(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {});
    std::ostringstream out;
    out << "# HELP evogait_http_requests_total HTTP requests answered, by method, route and status "
           "code.\n"
           "# TYPE evogait_http_requests_total counter\n";
    {
      std::lock_guard<std::mutex> lock(metrics_mutex);
      for (const auto& [key, n] : requests) {
        const auto& [method, route, code] = key;
        out << "evogait_http_requests_total{method=\"" << LabelValue(method) << "\",route=\""
            << LabelValue(route) << "\",code=\"" << code << "\"} " << n << "\n";
      }
    }
    bool database_up = true;
    std::map<std::string, long long> by_status;
    long long evaluations = 0;
    try {
      auto s = pool.Acquire();
      for (const char* st : kStatuses) by_status[st] = s->CountExperiments(st);
      constexpr int kPage = 500;
      for (int offset = 0;; offset += kPage) {
        const auto rows = s->ListExperiments("", kPage, offset);
        for (const auto& r : rows) evaluations += r.evaluations_done;
        if (static_cast<int>(rows.size()) < kPage) break;
      }
    } catch (const std::exception&) {
      database_up = false;
    }
    out << "# HELP evogait_database_up Whether the experiment database answered this scrape.\n"
           "# TYPE evogait_database_up gauge\n"
        << "evogait_database_up " << (database_up ? 1 : 0) << "\n";
    if (database_up) {
      out << "# HELP evogait_experiments Experiments in the database, by status.\n"
             "# TYPE evogait_experiments gauge\n";
      for (const char* st : kStatuses)
        out << "evogait_experiments{status=\"" << st << "\"} " << by_status[st] << "\n";
      out << "# HELP evogait_evaluations_total Evaluations stored in the database.\n"
             "# TYPE evogait_evaluations_total gauge\n"
          << "evogait_evaluations_total " << evaluations << "\n";
    }
    long long workers = 0, capacity = 0, busy = 0;
    try {
      for (const auto& w : farm.Workers()) {
        ++workers;
        capacity += w.capacity;
        busy += w.busy;
      }
    } catch (const std::exception&) {
      // Reported as no workers.
    }
    out << "# HELP evogait_workers Live simulator workers.\n"
           "# TYPE evogait_workers gauge\n"
        << "evogait_workers " << workers << "\n"
        << "# HELP evogait_worker_capacity Trials the live workers can run at once.\n"
           "# TYPE evogait_worker_capacity gauge\n"
        << "evogait_worker_capacity " << capacity << "\n"
        << "# HELP evogait_worker_busy Trials running on the live workers now.\n"
           "# TYPE evogait_worker_busy gauge\n"
        << "evogait_worker_busy " << busy << "\n";
    res.status = 200;
    res.set_content(out.str(), kPrometheus);
  }

  void OpenApi(const httplib::Request& req, httplib::Response& res, const Args&) {
    const QueryParams q(req, {});
    res.status = 200;
    res.set_content(std::string(OpenApiDocument()), kJson);
  }

  GatewayOptions options;
  Farm& farm;
  StorePool pool;
  std::vector<Route> routes;
  std::mutex metrics_mutex;
  std::map<std::tuple<std::string, std::string, int>, long long> requests;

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

  auto& svr = m.server;
  svr.set_payload_max_length(m.options.max_body_bytes);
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
