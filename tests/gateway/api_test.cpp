#include "api.h"
// Eigen (through the model) before httplib: <resolv.h> defines a macro _res that Eigen uses as a name.
#include "evogait/engines/trial.h"
#include "local_farm.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/experiment/runner.h"
#include "evogait/sim/trial_json.h"
#include "evogait/robot/robot_model.h"
#include "evogait/store/store.h"
#include "http.h"
#include "temp_dir.h"

namespace evogait::gateway {
namespace {

using nlohmann::json;

std::shared_ptr<const sim::SimModel> Nao() {
  static const auto model = sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath());
  return model;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json WalkingGenome() {
  return ParseJson(ReadText(std::string(EVOGAIT_CONFIG_DIR) + "/genomes/walking.json"), "walking");
}

json SmallExperiment(const std::string& name = "small") {
  return {{"name", name},       {"algorithm", "ga"}, {"population_size", 4},
          {"generations", 3},   {"seed", 11},        {"trial", {{"duration_s", 1}}},
          {"initial", "stance"}};
}

// A LocalFarm that also records the notifications it gets, and can be told to throw.
class TestFarm : public Farm, private experiment::Evaluator {
 public:
  TestFarm() : local_(Nao(), 2, "local-test") {}
  experiment::Evaluator& evaluator() override { return *this; }
  void Evaluate(const std::vector<experiment::EvaluationJob>& jobs,
                const std::function<void(std::size_t, const experiment::EvaluationOutcome&)>& on_done) override {
    if (evaluate_error) throw Error(*evaluate_error, "farm says no");
    if (before_evaluate) before_evaluate();
    local_.evaluator().Evaluate(jobs, on_done);
  }
  std::vector<WorkerInfo> Workers() override { return local_.evaluator().Workers(); }
  void NotifySubmitted(std::int64_t id) override {
    submitted.push_back(id);
    if (throw_on_notify) throw Error(ErrorCode::kInternal, "no evolution service");
  }
  void NotifyCancelled(std::int64_t id) override {
    cancelled.push_back(id);
    if (throw_on_notify) throw std::runtime_error("no evolution service");
  }

  std::vector<std::int64_t> submitted, cancelled;
  bool throw_on_notify = false;
  std::optional<ErrorCode> evaluate_error;
  std::function<void()> before_evaluate;  // runs in the request's thread, e.g. to hold it

 private:
  LocalFarm local_;
};

// The whole content of every table (each row's every column, quoted, in rowid order), to prove
// a request changed nothing. Fails the test, loudly, when any statement cannot run: a snapshot
// that silently skipped a table would prove nothing.
std::string Snapshot(const std::string& db_path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << "snapshot: cannot open " << db_path << ": " << sqlite3_errmsg(db);
    sqlite3_close(db);
    return "";
  }
  sqlite3_busy_timeout(db, 10000);
  auto rows = [&](const std::string& sql) {
    std::vector<std::string> out;
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "snapshot: " << sql << ": " << sqlite3_errmsg(db);
      return out;
    }
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(s, 0);
      out.emplace_back(t ? reinterpret_cast<const char*>(t) : "NULL");
    }
    if (rc != SQLITE_DONE) ADD_FAILURE() << "snapshot: " << sql << ": " << sqlite3_errmsg(db);
    sqlite3_finalize(s);
    return out;
  };
  std::string out;
  const auto tables = rows("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
  if (tables.empty()) ADD_FAILURE() << "snapshot: no tables in " << db_path;
  for (const auto& table : tables) {
    std::string row_sql;
    for (const auto& column : rows("SELECT name FROM pragma_table_info('" + table + "') ORDER BY cid"))
      row_sql += (row_sql.empty() ? "" : " || '|' || ") + std::string("quote(\"") + column + "\")";
    const auto content = rows("SELECT " + row_sql + " FROM \"" + table + "\" ORDER BY rowid");
    out += table + ": " + std::to_string(content.size()) + " rows\n";
    for (const auto& r : content) out += "  " + r + "\n";
  }
  sqlite3_close(db);
  return out;
}

void Exec(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  sqlite3_busy_timeout(db, 10000);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

store::EvaluationRow Row(std::int64_t experiment, int generation, int individual, double fitness,
                         bool fell = false) {
  store::EvaluationRow r;
  r.experiment_id = experiment;
  r.generation = generation;
  r.individual = individual;
  r.genes = gait::ToVector(gait::GenomeFromJson(WalkingGenome()));
  r.genes[0] = 0.1 + 0.2 * individual / 7.0;  // full-precision values that do not print short
  r.result.indicators.distance_m = fitness * 3;
  r.result.indicators.speed_mps = fitness;
  r.result.indicators.fell = fell;
  r.result.indicators.fall_time_s = fell ? 0.5 : -1;
  r.result.fitness = fitness;
  r.result.indicators.gait_time_s = 1;
  r.result.sim_time_s = 1.2;
  r.result.physics_steps = 600;
  r.wall_time_s = 0.25;
  r.worker = "w,\"1\"";  // needs CSV quoting
  return r;
}

struct Reply {
  int status = 0;
  std::string content_type;
  std::string body;
  httplib::Headers headers;
  json Json() const { return json::parse(body); }
};

std::string Header(const Reply& r, const std::string& key) {
  auto it = r.headers.find(key);
  return it == r.headers.end() ? "" : it->second;
}

// An HTTP/1.1 request on a plain socket, for requests httplib::Client cannot make (no
// Content-Type on a body, a malformed request line). Returns the raw response, read up to the
// end of its Content-Length.
// A TCP connection to 127.0.0.1:port (-1 if it cannot connect).
int ConnectLoopback(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

std::string RawRequest(int port, const std::string& request) {
  const int fd = ConnectLoopback(port);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = recv(fd, buf, sizeof(buf), 0)) > 0) {
    out.append(buf, static_cast<std::size_t>(n));
    const auto end = out.find("\r\n\r\n");
    if (end == std::string::npos) continue;
    const auto cl = out.find("Content-Length: ");
    const std::size_t length = cl < end ? std::stoul(out.substr(cl + 16)) : 0;
    if (out.size() >= end + 4 + length) break;
  }
  close(fd);
  return out;
}

class GatewayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Db();  // creates the database file
    StartGateway({});
  }
  void TearDown() override {
    gateway_.reset();  // stops before the farm and the directory go
  }

  void StartGateway(const std::string& token, std::size_t max_body = 1 << 20) {
    gateway_.reset();
    GatewayOptions o;
    o.db_path = db_path_;
    o.port = 0;
    o.bearer_token = token;
    o.max_body_bytes = max_body;
    o.model_path = robot::DefaultUrdfPath();
    gateway_ = std::make_unique<Gateway>(o, farm_);
    gateway_->Start();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", gateway_->port());
    client_->set_read_timeout(120);
    client_->set_write_timeout(120);
  }

  // Restarts the gateway on the test's database with options a test changes from the defaults.
  void RestartWith(const std::function<void(GatewayOptions&)>& change) {
    gateway_.reset();
    GatewayOptions o;
    o.db_path = db_path_;
    o.port = 0;
    change(o);
    gateway_ = std::make_unique<Gateway>(o, farm_);
    gateway_->Start();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", gateway_->port());
    client_->set_read_timeout(120);
  }

  Reply Call(const std::string& method, const std::string& path, const std::string& body = "",
             const std::string& content_type = "application/json", httplib::Headers headers = {}) {
    httplib::Request req;
    req.method = method;
    req.path = path;
    req.headers = std::move(headers);
    req.body = body;
    if (!body.empty() && !content_type.empty()) req.headers.emplace("Content-Type", content_type);
    auto res = client_->send(req);
    Reply r;
    if (!res) {
      ADD_FAILURE() << method << " " << path << ": no response (" << httplib::to_string(res.error())
                    << ")";
      return r;
    }
    r.status = res->status;
    r.content_type = res->get_header_value("Content-Type");
    r.body = res->body;
    r.headers = res->headers;
    return r;
  }
  Reply Get(const std::string& path, httplib::Headers headers = {}) {
    return Call("GET", path, "", "", headers);
  }
  Reply Post(const std::string& path, const json& body, httplib::Headers headers = {}) {
    return Call("POST", path, body.dump(), "application/json", std::move(headers));
  }

  std::unique_ptr<store::Store> Db() { return store::Store::Open(db_path_); }

  // Puts an experiment in any state with plain SQL, as another process might have.
  void ForceStatus(std::int64_t id, const char* status, const char* error = "") {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(db_path_.c_str(), &db), SQLITE_OK);
    sqlite3_busy_timeout(db, 10000);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db,
                       "UPDATE experiments SET status = ?1, error = NULLIF(?2, ''), "
                       "started_at = CASE WHEN ?1 = 'queued' THEN NULL ELSE '2026-01-01T00:00:00Z' END, "
                       "finished_at = CASE WHEN ?1 IN ('completed', 'cancelled', 'failed') "
                       "THEN '2026-01-01T00:00:01Z' END WHERE id = ?3",
                       -1, &st, nullptr);
    sqlite3_bind_text(st, 1, status, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 2, error, -1, SQLITE_TRANSIENT);
    sqlite3_bind_int64(st, 3, id);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_finalize(st);
    sqlite3_close(db);
  }

  std::int64_t Insert(const json& config, const std::string& status = "queued") {
    const auto c = experiment::ExperimentConfigFromJson(config);
    auto s = Db();
    const auto id =
        s->CreateExperiment(c.name, c.algorithm, experiment::ToJson(c).dump(),
                            static_cast<std::int64_t>(c.seed), experiment::PlannedEvaluations(c));
    if (status != "queued") ForceStatus(id, status.c_str());
    return id;
  }

  TempDir dir_;
  std::string db_path_ = dir_.File("gateway.sqlite");
  TestFarm farm_;
  std::unique_ptr<Gateway> gateway_;
  std::unique_ptr<httplib::Client> client_;
};

void ExpectJsonError(const Reply& r, int status, const std::string& fragment) {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.content_type, "application/json") << r.body;
  const json j = json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.body;
  ASSERT_TRUE(j.contains("error") && j["error"].is_string()) << r.body;
  EXPECT_NE(j["error"].get<std::string>().find(fragment), std::string::npos)
      << "error \"" << j["error"].get<std::string>() << "\" does not mention \"" << fragment
      << "\"";
}

}  // namespace

// A submission answers 201 with the id and location, and the experiment is stored as queued
// with its validated configuration before the response, even when notifying fails.
TEST_F(GatewayTest, SubmitStoresAQueuedExperiment) {
  farm_.throw_on_notify = true;
  const auto r = Post("/api/v1/experiments", SmallExperiment("walker"));
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  const json j = r.Json();
  const auto id = j["id"].get<std::int64_t>();
  EXPECT_EQ(j["status"], "queued");
  EXPECT_EQ(j["location"], "/api/v1/experiments/" + std::to_string(id));
  EXPECT_EQ(Header(r, "Location"), "/api/v1/experiments/" + std::to_string(id));
  EXPECT_EQ(farm_.submitted, std::vector<std::int64_t>{id});

  const auto row = Db()->GetExperiment(id);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(store::ToString(row->status), "queued");
  EXPECT_EQ(row->name, "walker");
  EXPECT_EQ(row->algorithm, "ga");
  EXPECT_EQ(row->seed, 11);
  EXPECT_EQ(row->evaluations_total, 12);
  const json stored = json::parse(row->config_json);
  EXPECT_EQ(stored,
            experiment::ToJson(experiment::ExperimentConfigFromJson(SmallExperiment("walker"))));
}

// A submission whose trial sets what every robust condition replaces is stored as given, and its
// answer carries a note that names the setting; a plain one has no notes.
TEST_F(GatewayTest, SubmitNotesSettingsThatRobustConditionsReplace) {
  EXPECT_FALSE(Post("/api/v1/experiments", SmallExperiment()).Json().contains("notes"));
  json config = SmallExperiment();
  config["robust"] = {{"conditions", 2}};
  config["trial"]["physics"] = {{"solver_iterations", 50}};
  const auto r = Post("/api/v1/experiments", config);
  ASSERT_EQ(r.status, 201) << r.body;
  const json j = r.Json();
  ASSERT_EQ(j["notes"].size(), 1u) << r.body;
  EXPECT_EQ(j["notes"][0].get<std::string>().rfind(
                "trial.physics.solver_iterations: every robust condition", 0),
            0u);
  const json stored = json::parse(Db()->GetExperiment(j["id"].get<std::int64_t>())->config_json);
  EXPECT_EQ(stored["trial"]["physics"]["solver_iterations"], 50);
}

// The list is newest first, filters by status and pages with limit and offset.
TEST_F(GatewayTest, ListFiltersAndPages) {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 5; ++i)
    ids.push_back(Insert(SmallExperiment(std::to_string(i).insert(0, "e")), i % 2 ? "running" : "queued"));

  const json all = Get("/api/v1/experiments").Json();
  EXPECT_EQ(all["total"], 5);
  EXPECT_EQ(all["limit"], 50);
  EXPECT_EQ(all["offset"], 0);
  ASSERT_EQ(all["experiments"].size(), 5u);
  EXPECT_EQ(all["experiments"][0]["id"], ids[4]);
  EXPECT_EQ(all["experiments"][0]["name"], "e4");
  EXPECT_EQ(all["experiments"][0]["evaluations_total"], 12);
  EXPECT_TRUE(all["experiments"][0]["best_fitness"].is_null());

  const json page = Get("/api/v1/experiments?limit=2&offset=1").Json();
  EXPECT_EQ(page["total"], 5);
  ASSERT_EQ(page["experiments"].size(), 2u);
  EXPECT_EQ(page["experiments"][0]["id"], ids[3]);
  EXPECT_EQ(page["experiments"][1]["id"], ids[2]);

  const json running = Get("/api/v1/experiments?status=running").Json();
  EXPECT_EQ(running["total"], 2);
  ASSERT_EQ(running["experiments"].size(), 2u);
  for (const auto& e : running["experiments"]) EXPECT_EQ(e["status"], "running");
  EXPECT_EQ(running["experiments"][0]["id"], ids[3]);
  EXPECT_EQ(running["experiments"][1]["id"], ids[1]);
}

// Progress counts stored evaluations and finished generations, and the rate is taken over the
// newest minute of evaluation time stamps only.
TEST_F(GatewayTest, GetReportsProgressFromStoredEvaluations) {
  const auto id = Insert(SmallExperiment("progress"), "running");
  {
    auto s = Db();
    for (int i = 0; i < 6; ++i)
      ASSERT_TRUE(s->InsertEvaluation(Row(id, i / 4, i % 4, 0.1 * (i + 1))));
    s->InsertGeneration({id, 0, 0.4, 0.25, 0.1, 0.05, 4, ""});
  }
  // One evaluation long ago, then five two seconds apart: 4 intervals over 8 s.
  Exec(db_path_,
       "UPDATE evaluations SET created_at = CASE individual + 4 * generation "
       "WHEN 0 THEN '2024-01-01T11:58:00.000Z' WHEN 1 THEN '2024-01-01T12:00:00.000Z' "
       "WHEN 2 THEN '2024-01-01T12:00:02.000Z' WHEN 3 THEN '2024-01-01T12:00:04.000Z' "
       "WHEN 4 THEN '2024-01-01T12:00:06.000Z' ELSE '2024-01-01T12:00:08.000Z' END");

  const auto r = Get("/api/v1/experiments/" + std::to_string(id));
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.Json();
  EXPECT_EQ(j["id"], id);
  EXPECT_EQ(j["name"], "progress");
  EXPECT_EQ(j["algorithm"], "ga");
  EXPECT_EQ(j["status"], "running");
  EXPECT_FALSE(j.contains("error"));
  EXPECT_EQ(j["config"]["population_size"], 4);
  EXPECT_TRUE(j["started_at"].is_string());
  EXPECT_TRUE(j["finished_at"].is_null());
  const json& p = j["progress"];
  EXPECT_EQ(p["evaluations_done"], 6);
  EXPECT_EQ(p["evaluations_total"], 12);
  EXPECT_EQ(p["generation"], 1);
  EXPECT_EQ(p["generations"], 3);
  EXPECT_DOUBLE_EQ(p["best_fitness"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(p["evaluations_per_s"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(p["eta_s"].get<double>(), 12.0);
}

// An experiment with no evaluations has no rate, no best and no estimate; a failed one shows its
// error.
TEST_F(GatewayTest, GetWithoutEvaluationsHasNullProgressFields) {
  const auto id = Insert(SmallExperiment());
  const json j = Get("/api/v1/experiments/" + std::to_string(id)).Json();
  EXPECT_EQ(j["status"], "queued");
  EXPECT_TRUE(j["started_at"].is_null());
  EXPECT_EQ(j["progress"]["evaluations_done"], 0);
  EXPECT_EQ(j["progress"]["generation"], 0);
  EXPECT_TRUE(j["progress"]["best_fitness"].is_null());
  EXPECT_EQ(j["progress"]["evaluations_per_s"], 0.0);
  EXPECT_TRUE(j["progress"]["eta_s"].is_null());

  ForceStatus(id, "failed", "stored configuration is invalid");
  const json f = Get("/api/v1/experiments/" + std::to_string(id)).Json();
  EXPECT_EQ(f["status"], "failed");
  EXPECT_EQ(f["error"], "stored configuration is invalid");
  EXPECT_TRUE(f["finished_at"].is_string());
}

// Cancelling a queued experiment answers 200 with it cancelled and notifies the farm; cancelling
// it again, or a completed one, answers 409 and changes nothing.
TEST_F(GatewayTest, CancelThenConflict) {
  const auto id = Insert(SmallExperiment());
  const auto done = Insert(SmallExperiment(), "completed");
  farm_.throw_on_notify = true;
  const auto r = Post("/api/v1/experiments/" + std::to_string(id) + "/cancel", json::object());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.Json()["status"], "cancelled");
  EXPECT_EQ(r.Json()["id"], id);
  EXPECT_EQ(store::ToString(Db()->GetExperiment(id)->status), "cancelled");
  EXPECT_EQ(farm_.cancelled, std::vector<std::int64_t>{id});

  const std::string before = Snapshot(db_path_);
  ExpectJsonError(Call("POST", "/api/v1/experiments/" + std::to_string(id) + "/cancel"), 409,
                  "cancelled");
  ExpectJsonError(Call("POST", "/api/v1/experiments/" + std::to_string(done) + "/cancel"), 409,
                  "completed");
  EXPECT_EQ(Snapshot(db_path_), before);
  EXPECT_EQ(farm_.cancelled.size(), 1u);
}

// /pareto serves a multi-objective experiment's objectives, the hypervolume of every stored
// front and one front (the last, or ?generation=G); other algorithms and absent generations
// get clear errors.
TEST_F(GatewayTest, ParetoFronts) {
  json config = SmallExperiment("multi");
  config["algorithm"] = "nsga2";
  config["nsga2"] = {{"objectives", {{{"indicator", "speed_mps"}, {"goal", "max"}},
                                     {{"indicator", "cost_of_transport"}, {"goal", "min"}, {"reference", 4}}}}};
  const auto r = Post("/api/v1/experiments", config);
  ASSERT_EQ(r.status, 201) << r.body;
  const std::int64_t id = r.Json()["id"];
  const auto path = "/api/v1/experiments/" + std::to_string(id) + "/pareto";
  const json empty = Get(path).Json();
  EXPECT_TRUE(empty["front"].is_null());
  EXPECT_TRUE(empty["hypervolume"].empty());
  ASSERT_EQ(empty["objectives"].size(), 2u);
  EXPECT_EQ(empty["objectives"][1]["indicator"], "cost_of_transport");
  EXPECT_EQ(empty["objectives"][1]["goal"], "min");
  EXPECT_EQ(empty["objectives"][1]["reference"], 4.0);
  EXPECT_EQ(empty["objectives"][0]["reference"], 0.0);  // the default for a maximised objective
  Db()->InsertParetoFront({id, 0, 0.25, R"([{"evaluation_id": 7, "objectives": {"speed_mps": 0.1, "cost_of_transport": 1.5}}])"});
  Db()->InsertParetoFront({id, 1, 0.5, R"([{"evaluation_id": 9, "objectives": {"speed_mps": 0.2, "cost_of_transport": 1.5}}])"});
  const json p = Get(path).Json();
  ASSERT_EQ(p["hypervolume"].size(), 2u);
  EXPECT_EQ(p["hypervolume"][1]["hypervolume"], 0.5);
  EXPECT_EQ(p["front"]["generation"], 1);
  EXPECT_EQ(p["front"]["members"][0]["evaluation_id"], 9);
  EXPECT_EQ(Get(path + "?generation=0").Json()["front"]["members"][0]["objectives"]["speed_mps"], 0.1);
  ExpectJsonError(Call("GET", path + "?generation=5"), 404, "no front for generation 5");
  const auto ga = Insert(SmallExperiment());
  ExpectJsonError(Call("GET", "/api/v1/experiments/" + std::to_string(ga) + "/pareto"), 409, "not multi-objective");
  config["nsga2"]["objectives"][0]["indicator"] = "no_such";
  ExpectJsonError(Post("/api/v1/experiments", config), 400, "nsga2.objectives[0].indicator");
}

// A running experiment can be cancelled too.
TEST_F(GatewayTest, CancelRunning) {
  const auto id = Insert(SmallExperiment(), "running");
  EXPECT_EQ(Call("POST", "/api/v1/experiments/" + std::to_string(id) + "/cancel").status, 200);
  EXPECT_EQ(store::ToString(Db()->GetExperiment(id)->status), "cancelled");
}

// The generation log comes back in order with every statistic.
TEST_F(GatewayTest, Generations) {
  const auto id = Insert(SmallExperiment(), "running");
  EXPECT_EQ(Get("/api/v1/experiments/" + std::to_string(id) + "/generations").Json()["generations"],
            json::array());
  {
    auto s = Db();
    s->InsertGeneration({id, 1, 0.9, 0.5, 0.2, 0.03, 4, ""});
    s->InsertGeneration({id, 0, 0.7, 0.4, 0.1, 0.05, 4, ""});
  }
  const json g =
      Get("/api/v1/experiments/" + std::to_string(id) + "/generations").Json()["generations"];
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0]["generation"], 0);
  EXPECT_EQ(g[1]["generation"], 1);
  EXPECT_EQ(g[1]["best_fitness"], 0.9);
  EXPECT_EQ(g[1]["mean_fitness"], 0.5);
  EXPECT_EQ(g[1]["worst_fitness"], 0.2);
  EXPECT_EQ(g[1]["diversity"], 0.03);
  EXPECT_EQ(g[1]["evaluations"], 4);
  EXPECT_TRUE(g[1]["finished_at"].is_string());
}

// Evaluations as JSON: filters, sort, order and paging select the same rows the store does.
TEST_F(GatewayTest, EvaluationsJson) {
  const auto id = Insert(SmallExperiment(), "running");
  {
    auto s = Db();
    const double fitness[] = {0.3, 0.9, 0.1, 0.5, 0.7, 0.2, 0.8, 0.4};
    for (int i = 0; i < 8; ++i) s->InsertEvaluation(Row(id, i / 4, i % 4, fitness[i], i == 5));
  }
  const std::string base = "/api/v1/experiments/" + std::to_string(id) + "/evaluations";
  const json all = Get(base).Json();
  EXPECT_EQ(all["total"], 8);
  EXPECT_EQ(all["limit"], 100);
  ASSERT_EQ(all["evaluations"].size(), 8u);
  // The first stored row, field by field against the values Row() wrote.
  const json& first = all["evaluations"][0];
  EXPECT_EQ(first["generation"], 0);
  EXPECT_EQ(first["individual"], 0);
  EXPECT_EQ(first["fitness"], 0.3);
  EXPECT_EQ(first["indicators"]["fitness"], 0.3);
  EXPECT_EQ(first["indicators"]["distance_m"], 0.3 * 3);
  EXPECT_EQ(first["indicators"]["speed_mps"], 0.3);
  EXPECT_EQ(first["indicators"]["fell"], false);
  EXPECT_EQ(first["indicators"]["fall_time_s"], -1.0);
  EXPECT_EQ(first["indicators"]["sim_time_s"], 1.2);
  EXPECT_EQ(first["indicators"]["physics_steps"], 600);
  EXPECT_EQ(first["wall_time_s"], 0.25);
  EXPECT_EQ(first["worker"], "w,\"1\"");
  EXPECT_EQ(first["genome"]["frequency_hz"], 0.1);
  EXPECT_EQ(all["evaluations"][5]["indicators"]["fell"], true);

  const json top = Get(base + "?sort=fitness&order=desc&limit=2&offset=1").Json();
  EXPECT_EQ(top["total"], 8);
  ASSERT_EQ(top["evaluations"].size(), 2u);
  EXPECT_EQ(top["evaluations"][0]["fitness"], 0.8);
  EXPECT_EQ(top["evaluations"][1]["fitness"], 0.7);

  const json g1 = Get(base + "?generation=1&fell=false&min_fitness=0.4").Json();
  EXPECT_EQ(g1["total"],
            3);  // 0.7, 0.8, 0.4; the fallen 0.2 and everything of generation 0 excluded
  for (const auto& e : g1["evaluations"]) {
    EXPECT_EQ(e["generation"], 1);
    EXPECT_EQ(e["indicators"]["fell"], false);
    EXPECT_GE(e["fitness"].get<double>(), 0.4);
  }
  const json fallen = Get(base + "?fell=true").Json();
  ASSERT_EQ(fallen["total"], 1);
  EXPECT_EQ(fallen["evaluations"][0]["fitness"], 0.2);
}

// Evaluations as CSV: the documented header, one line per row, and genes that round-trip bit for
// bit through the text; asked for by format=csv or by the Accept header.
TEST_F(GatewayTest, EvaluationsCsv) {
  const auto id = Insert(SmallExperiment(), "running");
  for (int i = 0; i < 3; ++i) Db()->InsertEvaluation(Row(id, 0, i, 0.1 * i));
  const auto stored = Db()->Evaluations(id, {});

  const auto r = Get("/api/v1/experiments/" + std::to_string(id) + "/evaluations?format=csv");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "text/csv");
  std::istringstream lines(r.body);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "id,experiment_id,generation,individual,frequency_hz,hip_pitch_amplitude_deg,hip_pitch_"
            "offset_deg,"
            "knee_pitch_amplitude_deg,knee_pitch_phase_rad,knee_pitch_offset_deg,ankle_pitch_"
            "amplitude_deg,"
            "ankle_pitch_phase_rad,ankle_pitch_offset_deg,swing_amplitude,ankle_pitch_gyro_gain_s,ankle_roll_gyro_gain_"
            "s,hip_roll_gyro_gain_s,heading_gain_per_rad,distance_m,speed_mps,"
            "lateral_deviation_m,"
            "accumulated_deviation_m,fell,fall_time_s,gait_time_s,sim_time_s,max_tilt_deg,"
            "min_torso_height_m,physics_steps,foot_slip_mps,flight_share,step_frequency_hz,step_length_m,"
            "swing_clearance_m,cop_margin_min_m,cop_within_share,"
            "mechanical_work_j,cost_of_transport,fitness,"
            "wall_time_s,worker,created_at");
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<std::string> cells;
    std::stringstream ss(rows[k]);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_GE(cells.size(), 14u);
    EXPECT_EQ(cells[0], std::to_string(stored[k].id));
    for (std::size_t g = 0; g < store::kGenes; ++g) {
      const double parsed = std::strtod(cells[4 + g].c_str(), nullptr);
      EXPECT_EQ(std::memcmp(&parsed, &stored[k].genes[g], sizeof(double)), 0)
          << "gene " << g << " printed as " << cells[4 + g];
    }
    EXPECT_NE(rows[k].find(",\"w,\"\"1\"\"\","), std::string::npos) << rows[k];  // quoted worker
  }
  EXPECT_NE(stored[1].genes[0], std::strtod(std::to_string(stored[1].genes[0]).c_str(), nullptr))
      << "the gene chosen must not survive six-digit printing";

  const auto by_accept =
      Get("/api/v1/experiments/" + std::to_string(id) + "/evaluations", {{"Accept", "text/csv"}});
  EXPECT_EQ(by_accept.content_type, "text/csv");
  EXPECT_EQ(by_accept.body, r.body);
  EXPECT_EQ(Header(by_accept, "X-Total-Count"), "3");
}

// The best evaluation is 404 until one is stored, then the highest fitness.
TEST_F(GatewayTest, BestIs404ThenTheFittest) {
  const auto id = Insert(SmallExperiment(), "running");
  const std::string path = "/api/v1/experiments/" + std::to_string(id) + "/best";
  ExpectJsonError(Get(path), 404, "no evaluations");
  for (int i = 0; i < 4; ++i) Db()->InsertEvaluation(Row(id, 0, i, i == 2 ? 0.95 : 0.1 * i));
  const auto r = Get(path);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.Json()["fitness"], 0.95);
  EXPECT_EQ(r.Json()["individual"], 2);
  EXPECT_EQ(r.Json()["indicators"]["speed_mps"], 0.95);
  EXPECT_EQ(r.Json()["indicators"]["distance_m"], 0.95 * 3);
}

// A single evaluation returns the simulator's own indicators and fitness, without a trajectory
// unless asked.
TEST_F(GatewayTest, EvaluateWithoutRecord) {
  const std::string before = Snapshot(db_path_);
  const auto r =
      Post("/api/v1/evaluations", {{"genome", WalkingGenome()}, {"trial", {{"duration_s", 1}}}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.Json();
  sim::TrialOptions o;
  o.duration_s = 1;
  const auto direct = sim::EvaluateGait(*Nao(), gait::GenomeFromJson(WalkingGenome()), o);
  // Against the simulator's own numbers, each by its name.
  EXPECT_EQ(j["indicators"]["distance_m"].get<double>(), direct.indicators.distance_m);
  EXPECT_EQ(j["indicators"]["speed_mps"].get<double>(), direct.indicators.speed_mps);
  EXPECT_EQ(j["indicators"]["lateral_deviation_m"].get<double>(), direct.indicators.lateral_deviation_m);
  EXPECT_EQ(j["indicators"]["fell"].get<bool>(), direct.indicators.fell);
  EXPECT_EQ(j["indicators"]["foot_slip_mps"].get<double>(), direct.indicators.foot_slip_mps);
  EXPECT_EQ(j["indicators"]["flight_share"].get<double>(), direct.indicators.flight_share);
  EXPECT_EQ(j["indicators"]["physics_steps"].get<long long>(), direct.physics_steps);
  EXPECT_EQ(j["fitness"].get<double>(), direct.fitness);
  EXPECT_EQ(j["worker"], "local-test");
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);  // measured, not left at its default
  EXPECT_FALSE(j.contains("trajectory"));
  EXPECT_EQ(Snapshot(db_path_), before);  // single evaluations are not stored
}

// With record the response carries the recorded trajectory.
TEST_F(GatewayTest, EvaluateWithRecord) {
  const auto r =
      Post("/api/v1/evaluations", {{"genome", WalkingGenome()},
                                   {"trial", {{"duration_s", 1}, {"record_rate_hz", 20}}},
                                   {"record", true}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.Json();
  ASSERT_TRUE(j.contains("trajectory"));
  EXPECT_EQ(j["trajectory"]["rate_hz"], 20);
  EXPECT_FALSE(j["trajectory"]["frames"].empty());
  EXPECT_EQ(j["trajectory"]["frames"][0]["position_m"].size(), 3u);
}

// Farm failures and a worker's refusal map through the one code -> HTTP table: 503 (no worker),
// 504 (timeout), 400 (rejected input), 502 (another protocol version), 429 (no free slot).
TEST_F(GatewayTest, EvaluateMapsFarmErrors) {
  const json body = {{"genome", WalkingGenome()}, {"trial", {{"duration_s", 1}}}};
  farm_.evaluate_error = ErrorCode::kUnavailable;
  ExpectJsonError(Post("/api/v1/evaluations", body), 503, "farm says no");
  farm_.evaluate_error = ErrorCode::kDeadlineExceeded;
  ExpectJsonError(Post("/api/v1/evaluations", body), 504, "farm says no");
  farm_.evaluate_error = ErrorCode::kInvalidArgument;
  ExpectJsonError(Post("/api/v1/evaluations", body), 400, "farm says no");
  farm_.evaluate_error = ErrorCode::kUnsupportedVersion;
  ExpectJsonError(Post("/api/v1/evaluations", body), 502, "farm says no");
  farm_.evaluate_error = ErrorCode::kResourceExhausted;
  ExpectJsonError(Post("/api/v1/evaluations", body), 429, "farm says no");
}

// The workers route lists the farm's workers and their total capacity.
TEST_F(GatewayTest, Workers) {
  const auto r = Get("/api/v1/workers");
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.Json();
  EXPECT_EQ(j["capacity"], 2);
  ASSERT_EQ(j["workers"].size(), 1u);
  EXPECT_EQ(j["workers"][0]["worker_id"], "local-test");
  EXPECT_EQ(j["workers"][0]["capacity"], 2);
  EXPECT_EQ(j["workers"][0]["busy"], 0);
  for (const char* key : {"host", "completed", "evaluations_per_s", "last_seen_s_ago"})
    EXPECT_TRUE(j["workers"][0].contains(key)) << key;
}

// The health check opens the database and reports its schema version.
TEST_F(GatewayTest, Healthz) {
  const auto r = Get("/api/v1/healthz");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.Json(), json({{"status", "ok"},
                            {"database", "ok"},
                            {"schema_version", store::Store::LatestSchemaVersion()}}));
}

// A database that cannot be opened makes the health check 503 with an error.
TEST(GatewayHealth, UnopenableDatabaseIs503) {
  TempDir dir;
  TestFarm farm;
  GatewayOptions o;
  o.db_path = dir.File("no-such-dir/gateway.sqlite");
  o.port = 0;
  Gateway g(o, farm);
  g.Start();
  httplib::Client c("127.0.0.1", g.port());
  auto r = c.Get("/api/v1/healthz");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503);
  const json j = json::parse(r->body);
  EXPECT_TRUE(j["error"].is_string());
  EXPECT_EQ(j["status"], "unavailable");
}

// Metrics count requests by method, route and code, and report experiment, evaluation and
// worker gauges in the Prometheus text format.
TEST_F(GatewayTest, MetricsCountRequests) {
  const auto id = Insert(SmallExperiment(), "running");
  Insert(SmallExperiment());
  Db()->InsertEvaluation(Row(id, 0, 0, 0.5));
  Get("/api/v1/healthz");
  Get("/api/v1/healthz");
  Get("/api/v1/experiments/" + std::to_string(id));
  Get("/api/v1/experiments/424242");
  Get("/api/v1/nowhere");
  const auto r = Get("/api/v1/metrics");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "text/plain; version=0.0.4");
  const std::string& m = r.body;
  for (const char* line :
       {"# TYPE evogait_http_requests_total counter\n",
        "evogait_http_requests_total{code=\"200\",method=\"GET\",route=\"/api/v1/healthz\"} 2\n",
        "evogait_http_requests_total{code=\"200\",method=\"GET\",route=\"/api/v1/experiments/"
        "{id}\"} 1\n",
        "evogait_http_requests_total{code=\"404\",method=\"GET\",route=\"/api/v1/experiments/"
        "{id}\"} 1\n",
        "evogait_http_requests_total{code=\"404\",method=\"GET\",route=\"unmatched\"} 1\n",
        "# TYPE evogait_experiments gauge\n", "evogait_experiments{status=\"queued\"} 1\n",
        "evogait_experiments{status=\"running\"} 1\n",
        "evogait_experiments{status=\"completed\"} 0\n", "# TYPE evogait_evaluations_total gauge\n",
        "evogait_evaluations_total 1\n", "# HELP evogait_workers ", "evogait_workers 1\n",
        "evogait_worker_capacity 2\n"})
    EXPECT_NE(m.find(line), std::string::npos) << "missing: " << line << "in\n" << m;
}

// The OpenAPI document parses, is version 3.0.3, describes every route with its methods, and
// every $ref in it resolves.
TEST_F(GatewayTest, OpenApiDescribesEveryRoute) {
  const auto r = Get("/api/v1/openapi.json");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "application/json");
  const json doc = json::parse(r.body);
  EXPECT_EQ(doc["openapi"], "3.0.3");
  EXPECT_EQ(doc["servers"][0]["url"], "/api/v1");
  // The router's own table, not a list typed here: every route it serves is described, and
  // the document describes no route it does not serve.
  std::set<std::pair<std::string, std::string>> served;
  for (const auto& [method, label] : gateway_->Routes()) {
    ASSERT_EQ(label.rfind("/api/v1/", 0), 0u) << label;
    served.insert({label.substr(7), Lower(method)});
  }
  EXPECT_GE(served.size(), 20u);
  for (const auto& [path, method] : served) {
    ASSERT_TRUE(doc["paths"].contains(path)) << path;
    ASSERT_TRUE(doc["paths"][path].contains(method)) << method << " " << path;
    EXPECT_TRUE(doc["paths"][path][method].contains("responses")) << method << " " << path;
  }
  const std::set<std::string> methods = {"get", "put", "post", "delete", "patch", "options", "head"};
  for (const auto& [path, item] : doc["paths"].items())
    for (const auto& [method, op] : item.items())
      if (methods.count(method)) {  // a path item also holds its "parameters"
        EXPECT_TRUE(served.count({path, method})) << "the document describes " << method << " " << path
                                                << ", which the router does not serve";
      }
  std::function<void(const json&)> check_refs = [&](const json& j) {
    if (j.is_object()) {
      if (j.contains("$ref")) {
        const std::string ref = j["$ref"];
        ASSERT_EQ(ref.rfind("#/", 0), 0u) << ref;
        EXPECT_TRUE(doc.contains(json::json_pointer(ref.substr(1)))) << "dangling " << ref;
      }
      for (const auto& item : j.items()) check_refs(item.value());
    } else if (j.is_array()) {
      for (const auto& item : j) check_refs(item);
    }
  };
  check_refs(doc);
}

// The OpenAPI schema of the trial options names every field the gateway returns in them (the
// options' own JSON, as GET /experiments/{id} carries it), for both servos, and no other.
TEST_F(GatewayTest, OpenApiTrialOptionsNameEveryField) {
  const json doc = json::parse(Get("/api/v1/openapi.json").body);
  const json& schema = doc["components"]["schemas"]["TrialOptions"];
  auto keys = [](const json& object) {
    std::set<std::string> k;
    for (const auto& item : object.items()) k.insert(item.key());
    return k;
  };
  sim::TrialOptions rows;
  rows.servo.model = sim::ServoModel::kConstraint;
  const json explicit_servo = sim::ToJson(sim::TrialOptions{}),
             constraint_servo = sim::ToJson(rows);
  EXPECT_EQ(keys(schema["properties"]), keys(explicit_servo));
  EXPECT_EQ(keys(schema["properties"]["physics"]["properties"]), keys(explicit_servo["physics"]));
  std::set<std::string> servo = keys(explicit_servo["servo"]);
  sim::TrialOptions dc;
  dc.servo.model = sim::ServoModel::kNaoDc;
  for (const auto& k : keys(sim::ToJson(dc)["servo"])) servo.insert(k);  // the nao-dc model's own fields
  EXPECT_TRUE(servo.count("velocity_response_s"));
  EXPECT_TRUE(servo.count("backlash_deg"));
  EXPECT_FALSE(constraint_servo["servo"].contains("velocity_response_s"));
  EXPECT_EQ(keys(schema["properties"]["servo"]["properties"]), servo);
}

// Bad requests of every kind get a 4xx with a JSON error naming the problem, and the database
// is unchanged afterwards.
TEST_F(GatewayTest, BadInputsAreRejectedWithoutChanges) {
  const auto id = Insert(SmallExperiment(), "running");
  Db()->InsertEvaluation(Row(id, 0, 0, 0.5));
  const std::string e = "/api/v1/experiments/" + std::to_string(id);
  const std::string before = Snapshot(db_path_);
  json wrong_type = SmallExperiment();
  wrong_type["population_size"] = "20";
  json unknown_field = SmallExperiment();
  unknown_field["populaton_size"] = 20;
  json zero = SmallExperiment();
  zero["population_size"] = 0;
  json huge = SmallExperiment();
  huge["generations"] = 100000;
  json bad_gene_config = SmallExperiment();
  bad_gene_config["initial_genomes"] = json::array({WalkingGenome()});
  bad_gene_config["initial_genomes"][0]["swing_amplitude"] = 150;
  json bad_trial = SmallExperiment();
  bad_trial["trial"]["duration_s"] = 61;
  json bad_gene = WalkingGenome();
  bad_gene["frequency_hz"] = 9;
  json missing_gene = WalkingGenome();
  missing_gene.erase("swing_amplitude");
  const std::string oversized = "{\"name\": \"" + std::string(1100000, 'x') + "\"}";

  struct Case {
    std::string method, path, body, content_type;
    int status;
    std::string fragment;
  };
  const std::vector<Case> cases = {
      {"POST", "/api/v1/experiments", "{\"name\": ", "application/json", 400, "request body"},
      {"POST", "/api/v1/experiments", "", "application/json", 400, "request body"},
      {"POST", "/api/v1/experiments", "[1, 2]", "application/json", 400, "expected a JSON object"},
      {"POST", "/api/v1/experiments", wrong_type.dump(), "application/json", 400,
       "population_size"},
      {"POST", "/api/v1/experiments", unknown_field.dump(), "application/json", 400,
       "populaton_size: unknown field"},
      {"POST", "/api/v1/experiments", zero.dump(), "application/json", 400, "population_size"},
      {"POST", "/api/v1/experiments", huge.dump(), "application/json", 400, "generations"},
      {"POST", "/api/v1/experiments", bad_gene_config.dump(), "application/json", 400,
       "swing_amplitude"},
      {"POST", "/api/v1/experiments", bad_trial.dump(), "application/json", 400,
       "trial.duration_s"},
      {"POST", "/api/v1/experiments", SmallExperiment().dump(), "text/plain", 415, "Content-Type"},
      {"POST", "/api/v1/experiments", SmallExperiment().dump(), "application/x-www-form-urlencoded",
       415, "Content-Type"},
      {"POST", "/api/v1/experiments", oversized, "application/json", 413, "larger than"},
      {"POST", "/api/v1/experiments?dry_run=1", SmallExperiment().dump(), "application/json", 400,
       "dry_run"},
      {"POST", "/api/v1/evaluations", "{}", "application/json", 400, "genome: missing field"},
      {"POST", "/api/v1/evaluations", json({{"genome", bad_gene}}).dump(), "application/json", 400,
       "genome.frequency_hz"},
      {"POST", "/api/v1/evaluations", json({{"genome", missing_gene}}).dump(), "application/json",
       400, "genome.swing_amplitude"},
      {"POST", "/api/v1/evaluations",
       json({{"genome", WalkingGenome()}, {"trial", {{"duraton_s", 1}}}}).dump(),
       "application/json", 400, "trial.duraton_s"},
      {"POST", "/api/v1/evaluations",
       json({{"genome", WalkingGenome()}, {"trial", {{"duration_s", 3600}}}}).dump(),
       "application/json", 400, "trial.duration_s"},
      {"POST", "/api/v1/evaluations", json({{"genome", WalkingGenome()}, {"record", "yes"}}).dump(),
       "application/json", 400, "record"},
      {"POST", "/api/v1/evaluations", json({{"genome", WalkingGenome()}, {"seed", 1}}).dump(),
       "application/json", 400, "seed: unknown field"},
      {"POST", "/api/v1/evaluations", "not json", "application/json", 400, "request body"},
      {"GET", "/api/v1/experiments/abc", "", "", 400, "id"},
      {"GET", "/api/v1/experiments/1.5", "", "", 400, "id"},
      {"GET", "/api/v1/experiments/-1", "", "", 400, "id"},
      {"GET", "/api/v1/experiments/999999", "", "", 404, "experiment 999999"},
      {"GET", "/api/v1/experiments/999999/generations", "", "", 404, "experiment 999999"},
      {"GET", "/api/v1/experiments/999999/evaluations", "", "", 404, "experiment 999999"},
      {"GET", "/api/v1/experiments/999999/best", "", "", 404, "experiment 999999"},
      {"POST", "/api/v1/experiments/999999/cancel", "", "", 404, "experiment 999999"},
      {"POST", "/api/v1/experiments/x1/cancel", "", "", 400, "id"},
      {"GET", "/api/v1/experiments/abc/evaluations", "", "", 400, "id"},
      {"GET", "/api/v1/experiments?limit=0", "", "", 400, "limit: must be an integer in [1, 500]"},
      {"GET", "/api/v1/experiments?limit=501", "", "", 400,
       "limit: must be an integer in [1, 500]"},
      {"GET", "/api/v1/experiments?limit=ten", "", "", 400, "limit"},
      {"GET", "/api/v1/experiments?offset=-1", "", "", 400, "offset"},
      {"GET", "/api/v1/experiments?status=sleeping", "", "", 400, "status"},
      {"GET", "/api/v1/experiments?limit=1&limit=2", "", "", 400, "limit: given more than once"},
      {"GET", "/api/v1/experiments?colour=red", "", "", 400, "colour: unknown query parameter"},
      {"GET", e + "/evaluations?sort=colour", "", "", 400, "sort: unknown column \"colour\""},
      {"GET", e + "/evaluations?order=up", "", "", 400, "order"},
      {"GET", e + "/evaluations?fell=maybe", "", "", 400, "fell"},
      {"GET", e + "/evaluations?generation=-1", "", "", 400, "generation"},
      {"GET", e + "/evaluations?min_fitness=high", "", "", 400, "min_fitness"},
      {"GET", e + "/evaluations?min_fitness=nan", "", "", 400, "min_fitness"},
      {"GET", e + "/evaluations?limit=10001", "", "", 400,
       "limit: must be an integer in [1, 10000]"},
      {"GET", e + "/evaluations?format=xml", "", "", 400, "format"},
      {"GET", "/api/v1/nowhere", "", "", 404, "no route"},
      {"GET", "/", "", "", 404, "dashboard is not built"},
      {"GET", "/api/v1/experiments/", "", "", 404, "no route"},
      {"DELETE", e, "", "", 409, "cancel it before deleting"},
      {"DELETE", e + "/cancel", "", "", 405, "not allowed"},
      {"PUT", "/api/v1/experiments", SmallExperiment().dump(), "application/json", 405,
       "not allowed"},
      {"GET", "/api/v1/evaluations", "", "", 405, "not allowed"},
      {"GET", e + "/cancel", "", "", 405, "not allowed"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.method + " " + c.path + " " + c.body.substr(0, 80));
    ExpectJsonError(Call(c.method, c.path, c.body, c.content_type), c.status, c.fragment);
  }
  EXPECT_EQ(Snapshot(db_path_), before);
  EXPECT_TRUE(farm_.submitted.empty());
  EXPECT_TRUE(farm_.cancelled.empty());
}

// 405 answers name the allowed methods in an Allow header.
TEST_F(GatewayTest, WrongMethodListsAllowedMethods) {
  const auto r = Call("DELETE", "/api/v1/experiments");
  EXPECT_EQ(r.status, 405);
  EXPECT_EQ(Header(r, "Allow"), "GET, POST");
}

// A body without a Content-Type is accepted as JSON; one with a JSON Content-Type and
// parameters is too.
TEST_F(GatewayTest, MissingOrParameterisedContentTypeIsJson) {
  const std::string body = SmallExperiment("raw").dump();
  const std::string raw = RawRequest(gateway_->port(),
                                     "POST /api/v1/experiments HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                     "Connection: close\r\nContent-Length: " +
                                         std::to_string(body.size()) + "\r\n\r\n" + body);
  EXPECT_EQ(raw.rfind("HTTP/1.1 201", 0), 0u) << raw;
  EXPECT_EQ(Call("POST", "/api/v1/experiments", body, "application/json; charset=utf-8").status,
            201);
  EXPECT_EQ(Db()->CountExperiments(store::ExperimentStatus::kQueued), 2);
}

// A POST without Content-Length has an empty body: a cancel works, a submission is a 400.
TEST_F(GatewayTest, PostWithoutContentLength) {
  const auto id = Insert(SmallExperiment());
  const std::string cancel =
      RawRequest(gateway_->port(), "POST /api/v1/experiments/" + std::to_string(id) +
                                       "/cancel HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(cancel.rfind("HTTP/1.1 200", 0), 0u) << cancel;
  EXPECT_EQ(store::ToString(Db()->GetExperiment(id)->status), "cancelled");
  const std::string submit =
      RawRequest(gateway_->port(),
                 "POST /api/v1/experiments HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(submit.rfind("HTTP/1.1 400", 0), 0u) << submit;
  EXPECT_NE(submit.find("request body"), std::string::npos) << submit;
  EXPECT_EQ(Db()->CountExperiments(std::nullopt), 1);
}

// A request httplib itself rejects (a malformed request line) still gets a JSON error.
TEST_F(GatewayTest, MalformedHttpGetsAJsonError) {
  const std::string raw = RawRequest(
      gateway_->port(), "BREW /api/v1/healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(raw.rfind("HTTP/1.1 400", 0), 0u) << raw;
  EXPECT_NE(raw.find("Content-Type: application/json"), std::string::npos) << raw;
  EXPECT_NE(raw.find("{\"error\":"), std::string::npos) << raw;
}

// With a token configured, every POST needs the right bearer token (401 otherwise, database
// unchanged) while GETs stay open.
TEST_F(GatewayTest, BearerTokenGuardsPosts) {
  StartGateway("s3cret");
  const auto id = Insert(SmallExperiment());
  const std::string before = Snapshot(db_path_);
  const std::string e = "/api/v1/experiments/" + std::to_string(id);
  const json evaluation = {{"genome", WalkingGenome()}, {"trial", {{"duration_s", 1}}}};
  for (const httplib::Headers& h :
       std::vector<httplib::Headers>{{},
                                     {{"Authorization", "Bearer wrong"}},
                                     {{"Authorization", "Bearer s3cret-and-more"}},
                                     {{"Authorization", "s3cret"}},
                                     {{"Authorization", "Basic czNjcmV0"}},
                                     {{"Authorization", "Bearer "}}}) {
    ExpectJsonError(Post("/api/v1/experiments", SmallExperiment(), h), 401,
                    "missing or invalid bearer token");
    ExpectJsonError(Call("POST", e + "/cancel", "", "", h), 401, "missing or invalid bearer token");
    ExpectJsonError(Post("/api/v1/evaluations", evaluation, h), 401,
                    "missing or invalid bearer token");
    // Even a malformed body is refused for the token first.
    ExpectJsonError(Call("POST", "/api/v1/experiments", "{", "application/json", h), 401,
                    "bearer token");
  }
  EXPECT_EQ(Header(Post("/api/v1/experiments", SmallExperiment()), "WWW-Authenticate"), "Bearer");
  EXPECT_EQ(Snapshot(db_path_), before);
  EXPECT_TRUE(farm_.submitted.empty());
  EXPECT_EQ(Get("/api/v1/experiments").status, 200);
  EXPECT_EQ(Get(e).status, 200);
  EXPECT_EQ(Get("/api/v1/healthz").status, 200);

  const httplib::Headers ok = {{"Authorization", "Bearer s3cret"}};
  EXPECT_EQ(Post("/api/v1/experiments", SmallExperiment(), ok).status, 201);
  EXPECT_EQ(Call("POST", e + "/cancel", "", "", ok).status, 200);
  EXPECT_EQ(Post("/api/v1/evaluations", evaluation, ok).status, 200);
}

// A port already in use makes Start throw kInternal; port 0 binds an ephemeral port.
TEST_F(GatewayTest, BusyPortFailsToStart) {
  EXPECT_GT(gateway_->port(), 0);
  GatewayOptions o;
  o.db_path = db_path_;
  o.port = gateway_->port();
  Gateway second(o, farm_);
  try {
    second.Start();
    FAIL() << "expected Start to throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInternal);
  }
  EXPECT_EQ(Get("/api/v1/healthz").status, 200);  // the first one still serves
}

// Stop ends serving and is idempotent; Start may not be called twice.
TEST_F(GatewayTest, StopEndsServing) {
  EXPECT_THROW(gateway_->Start(), Error);
  const int port = gateway_->port();
  gateway_->Stop();
  gateway_->Stop();
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(2);
  EXPECT_FALSE(c.Get("/api/v1/healthz"));
}

// A number that overflows a double is bad input: a 400 with a JSON error, nothing stored.
TEST_F(GatewayTest, NumberOverflowingADoubleIs400) {
  const std::string before = Snapshot(db_path_);
  for (const std::string& body : {std::string(R"({"name": "x", "population_size": 1e400})"),
                                 std::string(R"({"name": "x", "trial": {"duration_s": -1e400}})"),
                                 std::string(R"({"genome": {"frequency_hz": 1e999}})")}) {
    const std::string path = body.find("genome") != std::string::npos ? "/api/v1/evaluations" : "/api/v1/experiments";
    ExpectJsonError(Call("POST", path, body, "application/json"), 400, "out of range");
  }
  EXPECT_EQ(Snapshot(db_path_), before);
}

// Error messages print numbers as a person writes them.
TEST_F(GatewayTest, ErrorMessagesPrintNumbersAsWritten) {
  json long_trial = SmallExperiment();
  long_trial["trial"]["duration_s"] = 601;
  auto r = Post("/api/v1/experiments", long_trial);
  ExpectJsonError(r, 400, "trial.duration_s: 601 is outside [0.01, 600]");
  json fast_servo = SmallExperiment();
  fast_servo["trial"]["servo"] = {{"position_gain_per_s", 0.05}};
  r = Post("/api/v1/experiments", fast_servo);
  ExpectJsonError(r, 400, "0.05 is outside [0.1, 10000]");
  EXPECT_EQ(r.body.find("000000"), std::string::npos) << r.body;
}

// Clients that open connections, send half a request and wait do not hold up anyone else:
// with 64 of them open, a health check from another client is answered within a second (its
// client gives up after one second), and the server still serves afterwards.
TEST_F(GatewayTest, IdleConnectionsDoNotDelayOthers) {
  std::vector<int> idle;
  for (int i = 0; i < 64; ++i) {
    const int fd = ConnectLoopback(gateway_->port());
    ASSERT_GE(fd, 0);
    const std::string half = "GET /api/v1/healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n";
    ASSERT_EQ(send(fd, half.data(), half.size(), 0), static_cast<ssize_t>(half.size()));
    idle.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // every one is being read now
  httplib::Client impatient("127.0.0.1", gateway_->port());
  impatient.set_connection_timeout(1, 0);
  impatient.set_read_timeout(1, 0);
  impatient.set_write_timeout(1, 0);
  for (int i = 0; i < 3; ++i) {
    const auto res = impatient.Get("/api/v1/healthz");
    ASSERT_TRUE(res) << "no answer within 1 s with 64 idle connections open (" << httplib::to_string(res.error()) << ")";
    EXPECT_EQ(res->status, 200);
  }
  for (int fd : idle) close(fd);
  EXPECT_EQ(Get("/api/v1/experiments").status, 200);
}

// A silent connection is closed by the server after its read timeout, not held for ever.
TEST_F(GatewayTest, SilentConnectionsAreClosed) {
  RestartWith([](GatewayOptions& o) { o.read_timeout_s = 0.3; });
  const int fd = ConnectLoopback(gateway_->port());
  ASSERT_GE(fd, 0);
  timeval tv{10, 0};  // the test's own limit: far beyond the server's 0.3 s
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  char buf[64];
  const ssize_t n = recv(fd, buf, sizeof buf, 0);  // 0: the server closed the connection
  EXPECT_EQ(n, 0) << "the server kept a silent connection open";
  close(fd);
}

// The field names of every view, with their JSON types, pinned by a golden file that a person
// wrote and reviews (tests/gateway/golden/api_fields.json), not by the gateway's serializer.
// scripts/update-golden.sh rewrites the file from the responses, for a deliberate change.
void Shape(const json& j, const std::string& path, std::map<std::string, std::string>& out) {
  const char* type = j.is_object() ? "object" : j.is_array() ? "array" : j.is_boolean() ? "boolean"
                     : j.is_number_integer() ? "integer" : j.is_number() ? "number" : j.is_string() ? "string" : "null";
  if (!path.empty()) out[path] = type;
  if (j.is_object())
    for (const auto& item : j.items()) Shape(item.value(), path.empty() ? item.key() : path + "." + item.key(), out);
  if (j.is_array() && !j.empty()) Shape(j[0], path + "[]", out);
}

TEST_F(GatewayTest, FieldNamesMatchTheGoldenFile) {
  const auto id = Insert(SmallExperiment("golden"), "running");
  {
    auto s = Db();
    for (int i = 0; i < 2; ++i) s->InsertEvaluation(Row(id, 0, i, 0.2 + 0.1 * i));
    s->InsertGeneration({id, 0, 0.3, 0.25, 0.2, 0.01, 2, ""});
  }
  // The two rows a second apart, so that the rate (and so eta_s) is a number, not null as when
  // both land in the same millisecond.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(db_path_.c_str(), &db), SQLITE_OK);
    sqlite3_busy_timeout(db, 10000);
    EXPECT_EQ(sqlite3_exec(db,
                           "UPDATE evaluations SET created_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now', '-1 second') "
                           "WHERE individual = 0",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  const std::string e = "/api/v1/experiments/" + std::to_string(id);
  std::map<std::string, std::map<std::string, std::string>> shapes;
  auto add = [&](const std::string& name, const Reply& r) {
    ASSERT_EQ(r.status / 100, 2) << name << ": " << r.body;
    Shape(r.Json(), "", shapes[name]);
  };
  add("GET /experiments", Get("/api/v1/experiments"));
  add("GET /experiments/{id}", Get(e));
  add("GET /experiments/{id}/generations", Get(e + "/generations"));
  add("GET /experiments/{id}/evaluations", Get(e + "/evaluations"));
  add("GET /experiments/{id}/best", Get(e + "/best"));
  add("GET /workers", Get("/api/v1/workers"));
  add("GET /healthz", Get("/api/v1/healthz"));
  add("POST /experiments", Post("/api/v1/experiments", SmallExperiment("golden-2")));
  add("POST /evaluations", Post("/api/v1/evaluations", {{"genome", WalkingGenome()}, {"trial", {{"duration_s", 0.2}}}}));
  const auto csv = Get(e + "/evaluations?format=csv");
  json actual = json::object();
  for (const auto& [name, fields] : shapes) actual[name] = fields;
  actual["CSV header"] = csv.body.substr(0, csv.body.find('\n'));
  const std::string golden = std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/tests/gateway/golden/api_fields.json";
  // What the API answers now, next to the test binary (its working directory under ctest). The
  // golden file is only ever rewritten from it by scripts/update-golden.sh, on purpose.
  const std::string actual_path = std::filesystem::absolute("api_fields.actual.json").string();
  std::ofstream(actual_path) << actual.dump(2) << "\n";
  const json expected = json::parse(ReadText(golden), nullptr, false);
  ASSERT_FALSE(expected.is_discarded()) << "cannot read " << golden;
  for (const auto& item : expected.items())
    EXPECT_EQ(actual[item.key()], item.value())
        << item.key() << " differs from the golden file; if the change is meant, run scripts/update-golden.sh (the "
        << "answer is in " << actual_path << ")";
  EXPECT_EQ(actual.size(), expected.size());
}

// The generation list is served from a cache, which a new generation row invalidates.
TEST_F(GatewayTest, GenerationsFollowNewRows) {
  const auto id = Insert(SmallExperiment(), "running");
  const std::string path = "/api/v1/experiments/" + std::to_string(id) + "/generations";
  EXPECT_TRUE(Get(path).Json()["generations"].empty());
  Db()->InsertGeneration({id, 0, 0.4, 0.3, 0.2, 0.05, 4, ""});
  EXPECT_EQ(Get(path).Json()["generations"].size(), 1u);
  EXPECT_EQ(Get(path).Json()["generations"].size(), 1u);
  Db()->InsertGeneration({id, 1, 0.6, 0.3, 0.2, 0.05, 4, ""});
  const json g = Get(path).Json()["generations"];
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[1]["best_fitness"], 0.6);
}

// The unfiltered total comes from the experiment's counter and equals the filtered count's sum.
TEST_F(GatewayTest, EvaluationTotalsAgree) {
  const auto id = Insert(SmallExperiment(), "running");
  for (int i = 0; i < 6; ++i) Db()->InsertEvaluation(Row(id, i / 3, i % 3, 0.1 * i, i % 2 == 0));
  const std::string base = "/api/v1/experiments/" + std::to_string(id) + "/evaluations";
  EXPECT_EQ(Get(base).Json()["total"], 6);
  EXPECT_EQ(Get(base + "?fell=true").Json()["total"].get<int>() + Get(base + "?fell=false").Json()["total"].get<int>(), 6);
  EXPECT_EQ(Get(base + "?generation=1").Json()["total"], 3);
}

// A stored evaluation exported for a real Nao: a NAOqi script by default, JSON and CSV on
// request, refused with 400 naming the joint when the real robot cannot follow it.
TEST_F(GatewayTest, ExportsAStoredEvaluation) {
  const auto id = Insert(SmallExperiment("exported"), "running");
  Db()->InsertEvaluation(Row(id, 0, 0, 0.5));
  store::EvaluationRow over = Row(id, 0, 1, 0.1);
  over.genes[5] = 0.0;   // knee_pitch_offset_deg
  over.genes[3] = 30.0;  // knee_pitch_amplitude_deg: the knee swings past its stop
  Db()->InsertEvaluation(over);
  const auto rows = Db()->GenerationEvaluations(id, 0);
  const std::string base = "/api/v1/evaluations/" + std::to_string(rows[0].id) + "/export";
  const auto script = Get(base);
  ASSERT_EQ(script.status, 200) << script.body;
  EXPECT_EQ(script.content_type, "text/x-python");
  EXPECT_NE(script.body.find("angleInterpolation(NAMES, ANGLES, TIMES, True)"), std::string::npos);
  EXPECT_NE(script.body.find("experiment " + std::to_string(id)), std::string::npos);
  const auto j = Get(base + "?format=json&duration_s=2&rate_hz=20");
  ASSERT_EQ(j.status, 200) << j.body;
  EXPECT_EQ(j.Json()["names"].size(), 12u);
  EXPECT_EQ(j.Json()["times_s"].size(), 40u + 20u);  // 2 s of gait and 1 s back to standing at 20 Hz
  const auto csv = Get(base + "?format=csv");
  ASSERT_EQ(csv.status, 200);
  EXPECT_NE(csv.body.find("time_s,LHipYawPitch"), std::string::npos);
  ExpectJsonError(Get("/api/v1/evaluations/" + std::to_string(rows[1].id) + "/export"), 400, "KneePitch at ");
  ExpectJsonError(Get("/api/v1/evaluations/999999/export"), 404, "evaluation 999999");
  ExpectJsonError(Get(base + "?format=pdf"), 400, "format");
  ExpectJsonError(Get(base + "?rate_hz=0"), 400, "rate_hz");
}

// A stored evaluation cross-checked on the farm: both engines' indicators (Bullet's equal to a
// direct trial with the stored options), stored, and shown with the evaluation and as the best.
TEST_F(GatewayTest, CrosscheckIsStoredAndShown) {
  json config = SmallExperiment("checked");
  config["trial"] = {{"duration_s", 1}};
  const auto id = Insert(config, "running");
  Db()->InsertEvaluation(Row(id, 0, 0, 0.5));
  const auto row = Db()->GenerationEvaluations(id, 0).at(0);
  const std::string before = Snapshot(db_path_);
  ExpectJsonError(Post("/api/v1/evaluations/999999/crosscheck", json::object()), 404, "evaluation 999999");
  EXPECT_EQ(Snapshot(db_path_), before);

  const auto r = Call("POST", "/api/v1/evaluations/" + std::to_string(row.id) + "/crosscheck", "", "");
  ASSERT_EQ(r.status, 201) << r.body;
  const json c = r.Json();
  EXPECT_EQ(c["evaluation_id"], row.id);
  sim::TrialOptions o = experiment::ExperimentConfigFromJson(config).trial;
  o.seed = experiment::TrialSeed(11, 0, 0);
  const auto direct = sim::EvaluateGait(*Nao(), gait::FromVector(row.genes), o);
  EXPECT_EQ(c["bullet"]["distance_m"].get<double>(), direct.indicators.distance_m);
  EXPECT_EQ(c["bullet"]["physics_steps"].get<long long>(), direct.physics_steps);
  o.engine = sim::EngineKind::kMujoco;
  const auto in_mujoco = sim::EvaluateGait(*Nao(), gait::FromVector(row.genes), o);
  EXPECT_EQ(c["mujoco"]["distance_m"].get<double>(), in_mujoco.indicators.distance_m);
  EXPECT_EQ(c["agreement"]["same_outcome"], direct.indicators.fell == in_mujoco.indicators.fell);
  EXPECT_TRUE(c["agreement"]["torso_path_rms_m"].is_number());

  const json shown = Get("/api/v1/evaluations/" + std::to_string(row.id)).Json();
  ASSERT_EQ(shown["crosschecks"].size(), 1u);
  EXPECT_EQ(shown["crosschecks"][0]["mujoco"], c["mujoco"]);
  EXPECT_EQ(shown["experiment_id"], id);
  EXPECT_EQ(Get("/api/v1/experiments/" + std::to_string(id) + "/best").Json()["crosschecks"].size(), 1u);
  ExpectJsonError(Get("/api/v1/evaluations/999999"), 404, "evaluation 999999");
}

// POST /evaluations runs on the engine asked for; an unknown engine is a 400.
TEST_F(GatewayTest, EvaluateOnEitherEngine) {
  const json body = {{"genome", WalkingGenome()}, {"trial", {{"duration_s", 0.5}}}, {"engine", "mujoco"}};
  const auto r = Post("/api/v1/evaluations", body);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.Json()["engine"], "mujoco");
  sim::TrialOptions o;
  o.duration_s = 0.5;
  o.engine = sim::EngineKind::kMujoco;
  EXPECT_EQ(r.Json()["indicators"]["distance_m"].get<double>(),
            sim::EvaluateGait(*Nao(), gait::GenomeFromJson(WalkingGenome()), o).indicators.distance_m);
  ExpectJsonError(Post("/api/v1/evaluations", {{"genome", WalkingGenome()}, {"engine", "ode"}}), 400, "engine");
}

}  // namespace evogait::gateway

namespace evogait::gateway {
namespace {

// The trajectory of a stored evaluation is its trial again: the same indicators as stored (the
// trial computed here directly), a frame every 20 ms with the CPG's targets, served from the
// cache the second time; a stored row whose indicators were not that trial's says so.
TEST_F(GatewayTest, TrajectoryReplaysTheStoredTrial) {
  json config = SmallExperiment("replayed");
  const auto id = Insert(config, "completed");
  sim::TrialOptions o = experiment::ExperimentConfigFromJson(config).trial;
  o.seed = experiment::TrialSeed(11, 0, 0);
  store::EvaluationRow row = Row(id, 0, 0, 0.0);
  const gait::Genome g = gait::FromVector(row.genes);
  row.result = sim::EvaluateGait(*Nao(), g, o);
  Db()->InsertEvaluation(row);
  Db()->InsertEvaluation(Row(id, 0, 1, 0.5));  // made-up indicators
  const auto stored = Db()->GenerationEvaluations(id, 0);
  const std::string path = "/api/v1/evaluations/" + std::to_string(stored.at(0).id) + "/trajectory";
  const auto r = Get(path);
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = r.Json();
  EXPECT_TRUE(j["matches_stored"].get<bool>());
  EXPECT_FALSE(j["robust"].get<bool>());
  EXPECT_EQ(j["indicators"]["distance_m"].get<double>(), row.result.indicators.distance_m);
  const auto& t = j["trajectory"];
  EXPECT_EQ(t["rate_hz"].get<double>(), 50.0);
  const auto frames = t["frames"].size();
  EXPECT_NEAR(static_cast<double>(frames), (o.settle_s + o.duration_s) * 50 + 1, 2);
  ASSERT_EQ(t["targets_rad"].size(), frames);
  EXPECT_EQ(t["targets_rad"][0].size(), t["joint_names"].size());
  // Before the gait the targets are the neutral posture; late in it, the gait's own, as the
  // trial commanded them: those of the last control tick before the frame (held between ticks).
  EXPECT_EQ(t["targets_rad"][0].get<std::vector<double>>()[gait::Index(gait::LegJoint::kLKneePitch)],
            gait::NeutralPosture()[gait::Index(gait::LegJoint::kLKneePitch)]);
  const double tick_s = 1.0 / o.servo.control_rate_hz;
  const double t_last = t["frames"][frames - 1]["t_s"].get<double>() - t["gait_start_s"].get<double>();
  const double last_tick_s = (std::round(t_last / tick_s) - 1.0) * tick_s;
  EXPECT_NEAR(t["targets_rad"][frames - 1].get<std::vector<double>>()[gait::Index(gait::LegJoint::kLKneePitch)],
              gait::BlendedTargets(gait::MakePattern(g), last_tick_s, o.blend_s)[gait::Index(gait::LegJoint::kLKneePitch)],
              1e-9);
  farm_.evaluate_error = ErrorCode::kUnavailable;  // the cache answers without the farm
  EXPECT_EQ(Get(path).Json(), j);
  farm_.evaluate_error.reset();
  const auto other = Get("/api/v1/evaluations/" + std::to_string(stored.at(1).id) + "/trajectory").Json();
  EXPECT_FALSE(other["matches_stored"].get<bool>());
  ExpectJsonError(Get("/api/v1/evaluations/999999/trajectory"), 404, "evaluation 999999");
}

// Resume queues a failed or cancelled experiment again and nudges the evolution service;
// delete takes a finished experiment and all its rows, and refuses a running one.
TEST_F(GatewayTest, ResumeAndDelete) {
  const auto failed = Insert(SmallExperiment("failed"), "failed");
  const auto r = Call("POST", "/api/v1/experiments/" + std::to_string(failed) + "/resume", "", "");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.Json()["status"], "queued");
  EXPECT_EQ(Db()->GetExperiment(failed)->status, store::ExperimentStatus::kQueued);
  ASSERT_FALSE(farm_.submitted.empty());
  EXPECT_EQ(farm_.submitted.back(), failed);
  ExpectJsonError(Call("POST", "/api/v1/experiments/" + std::to_string(failed) + "/resume", "", ""), 409,
                  "only failed or cancelled experiments resume");

  const auto running = Insert(SmallExperiment("running"), "running");
  Db()->InsertEvaluation(Row(running, 0, 0, 0.5));
  const std::string before = Snapshot(db_path_);
  ExpectJsonError(Call("DELETE", "/api/v1/experiments/" + std::to_string(running)), 409, "cancel it before deleting");
  EXPECT_EQ(Snapshot(db_path_), before);
  ForceStatus(running, "completed");
  EXPECT_EQ(Call("DELETE", "/api/v1/experiments/" + std::to_string(running)).status, 204);
  EXPECT_FALSE(Db()->GetExperiment(running));
  EXPECT_EQ(Db()->CountAllEvaluations(), 0);
  ExpectJsonError(Call("DELETE", "/api/v1/experiments/" + std::to_string(running)), 404, "does not exist");
  EXPECT_TRUE(Db()->GetExperiment(failed));

  StartGateway("sesame");
  ForceStatus(failed, "failed");
  ExpectJsonError(Call("DELETE", "/api/v1/experiments/" + std::to_string(failed)), 401, "token");
  EXPECT_TRUE(Db()->GetExperiment(failed));
  EXPECT_EQ(Call("DELETE", "/api/v1/experiments/" + std::to_string(failed), "", "", {{"Authorization", "Bearer sesame"}}).status,
            204);
}

// Series: every evaluation's chosen fields, or an even subsample that keeps the best.
TEST_F(GatewayTest, SeriesSubsamplesAndKeepsTheBest) {
  const auto id = Insert(SmallExperiment("series"), "completed");
  for (int i = 0; i < 30; ++i) Db()->InsertEvaluation(Row(id, i / 10, i % 10, i == 17 ? 0.99 : 0.01 * i));
  const std::string base = "/api/v1/experiments/" + std::to_string(id) + "/series";
  const json all = Get(base + "?fields=fitness,speed_mps,frequency_hz").Json();
  EXPECT_EQ(all["total"], 30);
  EXPECT_EQ(all["count"], 30);
  EXPECT_EQ(all["columns"]["fitness"].size(), 30u);
  EXPECT_EQ(all["columns"]["speed_mps"][17].get<double>(), 0.99);
  EXPECT_EQ(all["columns"]["frequency_hz"].size(), 30u);
  // A feedback gain of open-loop genomes (left out of their JSON) is a gene like the others: 0.
  const json gains = Get(base + "?fields=heading_gain_per_rad,ankle_pitch_gyro_gain_s").Json();
  ASSERT_EQ(gains["columns"]["heading_gain_per_rad"].size(), 30u);
  EXPECT_EQ(gains["columns"]["heading_gain_per_rad"][4].get<double>(), 0.0);
  const json some = Get(base + "?fields=fitness&max_points=10").Json();
  EXPECT_EQ(some["step"], 3);
  EXPECT_EQ(some["count"], 11);  // ids 0, 3, ..., 27 and the best (17)
  const auto best = Db()->Best(id)->id;
  const auto ids = some["ids"].get<std::vector<std::int64_t>>();
  EXPECT_NE(std::find(ids.begin(), ids.end(), best), ids.end());
  ExpectJsonError(Get(base + "?fields=fitness,nonsense"), 400, "nonsense");
  ExpectJsonError(Get(base + "?max_points=2"), 400, "max_points");
  ExpectJsonError(Get("/api/v1/experiments/999999/series"), 404, "999999");
}

// The robot for the replay: every URDF link and joint, and the trajectory's joint order.
TEST_F(GatewayTest, RobotModelForTheReplay) {
  const json m = Get("/api/v1/robot").Json();
  const auto urdf = robot::RobotModel::LoadFile(robot::DefaultUrdfPath());
  EXPECT_EQ(m["links"].size(), urdf.links().size());
  EXPECT_EQ(m["joints"].size(), urdf.joints().size());
  EXPECT_EQ(m["root"], "torso");
  EXPECT_EQ(m["trajectory_joints"].size(), gait::kLegJointCount);
  EXPECT_EQ(m["trajectory_joints"][0], std::string(gait::LegJointName(static_cast<gait::LegJoint>(0))));
  for (const auto& l : m["links"])
    if (l["name"] == "l_ankle") {
      ASSERT_EQ(l["boxes"].size(), 1u);
      EXPECT_NEAR(l["boxes"][0]["size_m"][0].get<double>(), 0.162, 1e-12);
    }
}

// Another writer holding the database's write lock longer than the busy timeout: a submission
// answers 503 with Retry-After and stores nothing; reads go on (WAL); once the lock is gone
// the same submission is stored, once.
TEST_F(GatewayTest, BusyDatabaseIs503WithRetryAfterAndLosesNothing) {
  RestartWith([](GatewayOptions& o) { o.db_busy_timeout_s = 0.2; });
  const std::string before = Snapshot(db_path_);
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(db_path_.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto busy = Post("/api/v1/experiments", SmallExperiment("while-busy"));
  ExpectJsonError(busy, 503, "is busy");
  EXPECT_EQ(Header(busy, "Retry-After"), "1");
  EXPECT_EQ(Get("/api/v1/experiments").status, 200);  // readers are not blocked
  ASSERT_EQ(sqlite3_exec(holder, "ROLLBACK", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(holder);
  EXPECT_EQ(Snapshot(db_path_), before);
  EXPECT_EQ(Post("/api/v1/experiments", SmallExperiment("while-busy")).status, 201);
  EXPECT_EQ(Db()->CountExperiments(std::nullopt), 1);
}

// On-demand simulations are bounded: with the limit at one, a trajectory replay asked for while
// another runs answers 429 with Retry-After; the first completes, and the second, asked again,
// is served.
TEST_F(GatewayTest, OnDemandSimulationsBeyondTheLimitAre429) {
  const auto id = Insert(SmallExperiment(), "running");
  Db()->InsertEvaluation(Row(id, 0, 0, 0.5));
  Db()->InsertEvaluation(Row(id, 0, 1, 0.25));
  RestartWith([](GatewayOptions& o) { o.max_on_demand_simulations = 1; });
  const int port = gateway_->port();
  std::mutex m;
  std::condition_variable cv;
  bool entered = false, release = false;
  farm_.before_evaluate = [&] {
    std::unique_lock<std::mutex> lock(m);
    entered = true;
    cv.notify_all();
    cv.wait(lock, [&] { return release; });
  };
  const auto first_id = Db()->Evaluations(id, {})[0].id;
  const auto second_id = Db()->Evaluations(id, {})[1].id;
  int first_status = 0;
  std::thread first([&] {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(120);
    auto r = c.Get("/api/v1/evaluations/" + std::to_string(first_id) + "/trajectory");
    first_status = r ? r->status : -1;
  });
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(60), [&] { return entered; }));
  }
  const auto refused = Get("/api/v1/evaluations/" + std::to_string(second_id) + "/trajectory");
  ExpectJsonError(refused, 429, "on-demand simulations: 1 already running");
  EXPECT_EQ(Header(refused, "Retry-After"), "1");
  {
    std::lock_guard<std::mutex> lock(m);
    release = true;
  }
  cv.notify_all();
  first.join();
  EXPECT_EQ(first_status, 200);
  farm_.before_evaluate = nullptr;
  EXPECT_EQ(Get("/api/v1/evaluations/" + std::to_string(second_id) + "/trajectory").status, 200);
}

// The status code of a raw request line's response ("HTTP/1.1 404 ..." -> 404), and its body.
std::pair<int, std::string> RawGet(int port, const std::string& target) {
  const std::string r =
      RawRequest(port, "GET " + target + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
  const auto sp = r.find(' ');
  const int status = sp == std::string::npos ? 0 : std::atoi(r.c_str() + sp + 1);
  const auto end = r.find("\r\n\r\n");
  return {status, end == std::string::npos ? "" : r.substr(end + 4)};
}

// The dashboard's files are served at / with their types and no-cache; only the files its
// bundle lists, and nothing outside the folder: not an absolute path, a decoded NUL, a
// traversal, a file the bundle does not list, or a listed symlink leading out.
TEST_F(GatewayTest, ServesTheDashboard) {
  ExpectJsonError(Get("/"), 404, "dashboard is not built");
  const std::string web = dir_.File("web");
  std::filesystem::create_directories(web);
  std::ofstream(web + "/index.html") << "<!doctype html><title>evogait</title>";
  std::ofstream(web + "/app.js") << "console.log(1);";
  std::ofstream(web + "/unlisted.js") << "console.log(2);";
  const std::string secret = dir_.File("secret.txt");
  std::ofstream(secret) << "the token is hunter2";
  std::filesystem::create_symlink(secret, web + "/out.js");
  std::ofstream(web + "/bundle.json") << R"({"files": ["index.html", "app.js", "out.js"]})";
  RestartWith([&](GatewayOptions& o) { o.web_dir = web; });
  const auto index = Get("/");
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  EXPECT_NE(index.body.find("<title>evogait</title>"), std::string::npos);
  const auto it = index.headers.find("Cache-Control");
  ASSERT_NE(it, index.headers.end());
  EXPECT_EQ(it->second, "no-cache");
  EXPECT_EQ(Get("/index.html").status, 200);
  EXPECT_EQ(Get("/app.js").content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(Get("/missing.js").status, 404);
  EXPECT_EQ(Get("/unlisted.js").status, 404);     // in the folder, not in the bundle
  EXPECT_EQ(Get("/bundle.json").status, 404);     // the list itself is not served
  EXPECT_EQ(Get("/%2e%2e/gateway.sqlite").status, 404);
  const std::string passwd = std::filesystem::exists("/etc/passwd") ? "/etc/passwd" : secret;
  const int port = gateway_->port();
  for (const std::string& probe :
       {"/" + passwd, "/%2F" + passwd.substr(1), std::string("//proc/self/environ"),
        std::string("/%2Fproc%2Fself%2Fenviron"), "/" + secret, std::string("/index.html%00.png"),
        std::string("/app.js%00"), std::string("/out.js"), std::string("/../secret.txt"),
        std::string("/%2e%2e/secret.txt"), std::string("/%2e%2e%2fsecret.txt"),
        std::string("/.%2e/.%2e/etc/passwd"), std::string("/..%5csecret.txt"),
        std::string("/./index.html"), std::string("/web/../index.html")}) {
    const auto [status, body] = RawGet(port, probe);
    EXPECT_TRUE(status == 404 || status == 400) << probe << " answered " << status;
    EXPECT_EQ(body.find("root:"), std::string::npos) << probe;
    EXPECT_EQ(body.find("hunter2"), std::string::npos) << probe;
    EXPECT_EQ(body.find("PATH="), std::string::npos) << probe;
    EXPECT_EQ(body.find("<title>"), std::string::npos) << probe;
  }
  EXPECT_EQ(Get("/api/v1/healthz").status, 200);  // the API is still the API
}

}  // namespace
}  // namespace evogait::gateway
