// The distributed system with real processes on loopback DDS: an evolution service, simulator
// workers, a real SQLite file. Failures are real SIGKILLs.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>
#include <set>

#include "evogait/experiment/experiment_config.h"
#include "evogait/experiment/runner.h"
#include "evogait/local_evaluator/local_evaluator.h"
#include "evogait/store/store.h"
#include "service_process.h"
// httplib after Eigen (through the evaluator): <resolv.h> defines a macro _res that Eigen uses.
#include <httplib.h>

namespace {

using evogait::experiment::ExperimentConfig;
namespace fs = std::filesystem;

class Distributed : public ServiceTest {
 protected:
  Distributed() : ServiceTest("evogait-dist") {}

  static ExperimentConfig Config(int population, int generations) {
    ExperimentConfig c;
    c.name = "distributed";
    c.algorithm = "ga";
    c.population_size = population;
    c.generations = generations;
    c.seed = 21;
    c.initial = "stance";
    c.trial.duration_s = 2.0;
    c.trial.settle_s = 0.5;
    return c;
  }
  std::int64_t Submit(const ExperimentConfig& c) {
    auto s = evogait::store::Store::Open(db_);
    return s->CreateExperiment(c.name, c.algorithm, evogait::experiment::ToJson(c).dump(), static_cast<std::int64_t>(c.seed),
                               evogait::experiment::PlannedEvaluations(c));
  }
  long long Stored(std::int64_t id) {
    try {
      auto s = evogait::store::Store::Open(db_);
      return s->GetExperiment(id)->evaluations_done;
    } catch (...) {
      return -1;
    }
  }
  std::string Status(std::int64_t id) {
    auto s = evogait::store::Store::Open(db_);
    return std::string(evogait::store::ToString(s->GetExperiment(id)->status));
  }
  // The best genome and fitness the in-process runner finds for the same configuration.
  nlohmann::json Reference(const ExperimentConfig& c) {
    const std::string path = (dir_ / "reference.sqlite").string();
    auto s = evogait::store::Store::Open(path);
    const auto id = s->CreateExperiment(c.name, c.algorithm, evogait::experiment::ToJson(c).dump(), 0,
                                        evogait::experiment::PlannedEvaluations(c));
    evogait::experiment::LocalEvaluator ev(evogait::sim::SimModel::LoadFile(evogait::sim::SimModel::DefaultUrdfPath()), 2, "ref");
    evogait::experiment::RunExperiment(*s, id, ev);
    return evogait::experiment::Summary(*s, id)["best"];
  }
  void ExpectExactlyOnce(std::int64_t id, long long total) {
    auto s = evogait::store::Store::Open(db_);
    evogait::store::EvaluationQuery q;
    q.limit = 100000;
    const auto rows = s->Evaluations(id, q);
    EXPECT_EQ(static_cast<long long>(rows.size()), total);
    std::set<std::pair<int, int>> keys;
    for (const auto& r : rows) keys.insert({r.generation, r.individual});
    EXPECT_EQ(static_cast<long long>(keys.size()), total);
  }

};

// Two simulator processes share a whole experiment; the result equals the in-process runner's.
TEST_F(Distributed, TwoWorkersRunAnExperimentLikeTheLocalRunner) {
  auto c = Config(8, 4);
  c.crosscheck_top = 1;  // and the best is judged in MuJoCo on the farm when it completes
  const auto id = Submit(c);
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "worker-a"}, Log("a"));
  ServiceProcess b("evogait-simulator", {"--threads", "1", "--id", "worker-b"}, Log("b"));
  ASSERT_TRUE(WaitFor([&] { return Status(id) == "completed"; }, 120)) << Status(id);
  ExpectExactlyOnce(id, 32);
  auto s = evogait::store::Store::Open(db_);
  std::set<std::string> workers;
  evogait::store::EvaluationQuery q;
  q.limit = 1000;
  for (const auto& r : s->Evaluations(id, q)) workers.insert(r.worker);
  EXPECT_TRUE(workers.count("worker-a")) << "worker-a got no trials";
  EXPECT_TRUE(workers.count("worker-b")) << "worker-b got no trials";
  const auto best = evogait::experiment::Summary(*s, id)["best"];
  const auto ref = Reference(c);
  EXPECT_EQ(best["genome"], ref["genome"]);
  EXPECT_EQ(best["fitness"], ref["fitness"]);
  const auto checks = s->Crosschecks(best["id"].get<std::int64_t>());
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(checks[0].bullet_json)["fitness"], best["fitness"]);
  EXPECT_TRUE(nlohmann::json::parse(checks[0].mujoco_json).contains("foot_slip_mps"));
}

// A simulator killed with SIGKILL mid-run: its trials go to the other worker and the experiment
// completes with every evaluation stored exactly once.
TEST_F(Distributed, KillingAWorkerLosesNothing) {
  const auto c = Config(8, 5);
  const auto id = Submit(c);
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2", "--worker-timeout", "1.5"}, Log("evolution"));
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "victim"}, Log("victim"));
  ServiceProcess b("evogait-simulator", {"--threads", "1", "--id", "survivor"}, Log("survivor"));
  ASSERT_TRUE(WaitFor([&] { return Stored(id) >= 6; }, 120));
  a.Kill();
  ASSERT_TRUE(WaitFor([&] { return Status(id) == "completed"; }, 180)) << Status(id);
  ExpectExactlyOnce(id, 40);
  const auto ref = Reference(c);
  auto s = evogait::store::Store::Open(db_);
  EXPECT_EQ(evogait::experiment::Summary(*s, id)["best"]["fitness"], ref["fitness"]);
}

// The evolution service killed with SIGKILL mid-run and restarted finishes the experiment with
// the same result as an uninterrupted run.
TEST_F(Distributed, KillingTheEvolutionServiceAndRestartingGivesTheSameResult) {
  const auto c = Config(8, 5);
  const auto id = Submit(c);
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "w1"}, Log("w1"));
  ServiceProcess b("evogait-simulator", {"--threads", "1", "--id", "w2"}, Log("w2"));
  {
    ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2", "--lease", "2"}, Log("evolution1"));
    ASSERT_TRUE(WaitFor([&] { return Stored(id) >= 13; }, 120));
    evolution.Kill();
  }
  const long long before = Stored(id);
  EXPECT_LT(before, 40);
  // A new service: the killed one's lease lapses within 2 s, then this one takes it.
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2", "--lease", "2"}, Log("evolution2"));
  ASSERT_TRUE(WaitFor([&] { return Status(id) == "completed"; }, 180)) << Status(id);
  ExpectExactlyOnce(id, 40);
  const auto ref = Reference(c);
  auto s = evogait::store::Store::Open(db_);
  const auto best = evogait::experiment::Summary(*s, id)["best"];
  EXPECT_EQ(best["genome"], ref["genome"]);
  EXPECT_EQ(best["fitness"], ref["fitness"]);
}

// The trials the simulators ran for an experiment, from their debug logs: (generation,
// individual) -> how many times.
std::map<std::pair<int, int>, int> TrialsRun(const std::vector<std::string>& logs, std::int64_t id) {
  std::map<std::pair<int, int>, int> runs;
  const std::string marker = " done: experiment " + std::to_string(id) + " generation ";
  for (const auto& path : logs) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      const auto at = line.find(marker);
      if (at == std::string::npos) continue;
      int g = -1, i = -1;
      if (std::sscanf(line.c_str() + at + marker.size(), "%d individual %d", &g, &i) == 2) ++runs[{g, i}];
    }
  }
  return runs;
}

// How many lines of a log contain `text`.
int CountLines(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.find(text) != std::string::npos;
  return n;
}

// Two evolution services on one database: the lease gives each experiment to one of them, so
// every trial runs once (counted in the simulators' own logs), both services work, and the
// results equal the in-process runner's.
TEST_F(Distributed, TwoEvolutionServicesOnOneDatabaseRunEveryTrialOnce) {
  const auto c1 = Config(6, 3);
  auto c2 = Config(6, 3);
  c2.seed = 22;
  const auto first = Submit(c1);
  const auto second = Submit(c2);
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "w1", "--log-level", "debug"}, Log("w1"));
  ServiceProcess b("evogait-simulator", {"--threads", "1", "--id", "w2", "--log-level", "debug"}, Log("w2"));
  // A lease long enough that a loaded machine (the suite runs two tests at once on two cores)
  // never misses a whole lease of renewals: a lapsed lease is taken over, by design, and then
  // a trial may run twice.
  ServiceProcess e1("evogait-evolution", {"--db", db_, "--poll", "0.2", "--lease", "8"}, Log("e1"));
  ServiceProcess e2("evogait-evolution", {"--db", db_, "--poll", "0.2", "--lease", "8"}, Log("e2"));
  ASSERT_TRUE(WaitFor([&] { return Status(first) == "completed" && Status(second) == "completed"; }, 240))
      << Status(first) << " " << Status(second);
  for (const auto id : {first, second}) {
    ExpectExactlyOnce(id, 18);
    // The simulated ones (an elite carried over is copied, its worker "cache").
    std::set<std::pair<int, int>> simulated;
    evogait::store::EvaluationQuery q;
    q.limit = 1000;
    for (const auto& r : evogait::store::Store::Open(db_)->Evaluations(id, q))
      if (r.worker != "cache") simulated.insert({r.generation, r.individual});
    // A worker logs a trial after it sends the result, so its last line may reach its log a
    // moment after the experiment completes.
    std::map<std::pair<int, int>, int> runs;
    std::set<std::pair<int, int>> ran;
    WaitFor(
        [&] {
          runs = TrialsRun({Log("w1"), Log("w2")}, id);
          ran.clear();
          for (const auto& [key, n] : runs) ran.insert(key);
          return ran == simulated;
        },
        10);
    EXPECT_EQ(ran, simulated) << "experiment " << id;
    EXPECT_GE(ran.size(), 12u);
    for (const auto& [key, n] : runs)
      EXPECT_EQ(n, 1) << "experiment " << id << " generation " << key.first << " individual "
                      << key.second << " ran " << n << " times";
    const std::string started = "experiment " + std::to_string(id) + " running";
    EXPECT_EQ(CountLines(Log("e1"), started) + CountLines(Log("e2"), started), 1) << started;
  }
  // Each service took the first free experiment it saw; with two, both are usually busy, but
  // one may take both if it scans first: what must hold is that none ran twice (above).
  auto s = evogait::store::Store::Open(db_);
  EXPECT_FALSE(s->GetLease(first)) << "a finished experiment's lease is given up";
  EXPECT_FALSE(s->GetLease(second));
  EXPECT_EQ(evogait::experiment::Summary(*s, first)["best"]["fitness"], Reference(c1)["fitness"]);
}

// The service that holds an experiment killed with SIGKILL mid-run: the other service, which
// shares the database, takes its lease once it lapses and finishes the experiment; no
// evaluation is lost or stored twice, and the result is an uninterrupted run's.
TEST_F(Distributed, ASecondEvolutionServiceFinishesAKilledOwnersExperiment) {
  const auto c = Config(8, 5);
  const auto id = Submit(c);
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "w1"}, Log("w1"));
  ServiceProcess b("evogait-simulator", {"--threads", "1", "--id", "w2"}, Log("w2"));
  ServiceProcess owner("evogait-evolution", {"--db", db_, "--poll", "0.2", "--lease", "2"}, Log("owner"));
  std::string owner_id;
  ASSERT_TRUE(WaitFor([&] {
    auto s = evogait::store::Store::Open(db_);
    const auto lease = s->GetLease(id);
    if (lease) owner_id = lease->owner;
    return lease.has_value();
  }, 60));
  ServiceProcess standby("evogait-evolution", {"--db", db_, "--poll", "0.2", "--lease", "2"}, Log("standby"));
  ASSERT_TRUE(WaitFor([&] { return Stored(id) >= 13; }, 120));
  EXPECT_EQ(evogait::store::Store::Open(db_)->GetLease(id)->owner, owner_id) << "the standby took a live lease";
  EXPECT_EQ(CountLines(Log("standby"), "experiment " + std::to_string(id) + " running"), 0);
  owner.Kill();
  EXPECT_LT(Stored(id), 40);
  ASSERT_TRUE(WaitFor([&] { return Status(id) == "completed"; }, 180)) << Status(id);
  EXPECT_EQ(CountLines(Log("standby"), "experiment " + std::to_string(id) + " running"), 1);
  ExpectExactlyOnce(id, 40);
  const auto ref = Reference(c);
  auto s = evogait::store::Store::Open(db_);
  const auto best = evogait::experiment::Summary(*s, id)["best"];
  EXPECT_EQ(best["genome"], ref["genome"]);
  EXPECT_EQ(best["fitness"], ref["fitness"]);
}

// The gateway and the evolution service write the database at once under load: while an
// experiment runs (one transaction per evaluation), four clients submit and cancel sixty
// experiments through the gateway. Every submission is stored (a 503 is retried after its
// Retry-After), each ends cancelled or completed, the running experiment stores every
// evaluation once and ends as an uninterrupted run.
TEST_F(Distributed, GatewayAndEvolutionServiceWriteAtOnce) {
  const auto c = Config(8, 5);
  const auto id = Submit(c);
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "w1"}, Log("w1"));
  ServiceProcess b("evogait-simulator", {"--threads", "1", "--id", "w2"}, Log("w2"));
  ServiceProcess gateway("evogait-gateway", {"--db", db_, "--port", "0"}, Log("gateway"));
  const int port = WaitForGatewayPort(Log("gateway"), 30);
  ASSERT_GT(port, 0) << "the gateway logged no port";
  ASSERT_TRUE(WaitFor([&] { return Stored(id) >= 2; }, 120));
  std::mutex m;
  std::vector<std::int64_t> submitted;
  std::atomic<int> busy{0}, failures{0};
  auto call = [&](httplib::Client& http, const std::string& path, const std::string& body) {
    auto r = http.Post(path, body, "application/json");
    for (int attempt = 0; attempt < 50 && r && r->status == 503 && r->has_header("Retry-After"); ++attempt) {
      ++busy;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      r = http.Post(path, body, "application/json");
    }
    return r;
  };
  std::vector<std::thread> clients;
  for (int k = 0; k < 4; ++k)
    clients.emplace_back([&, k] {
      httplib::Client http("127.0.0.1", port);
      http.set_read_timeout(60);
      for (int i = 0; i < 15; ++i) {
        const nlohmann::json config = {{"name", "load-" + std::to_string(k) + "-" + std::to_string(i)},
                                       {"algorithm", "random"}, {"population_size", 2}, {"generations", 1},
                                       {"seed", 100 * k + i}, {"trial", {{"duration_s", 0.5}}}};
        const auto r = call(http, "/api/v1/experiments", config.dump());
        if (!r || r->status != 201) {
          ++failures;
          continue;
        }
        const auto new_id = nlohmann::json::parse(r->body)["id"].get<std::int64_t>();
        {
          std::lock_guard<std::mutex> lock(m);
          submitted.push_back(new_id);
        }
        const auto cancel = call(http, "/api/v1/experiments/" + std::to_string(new_id) + "/cancel", "");
        if (!cancel || (cancel->status != 200 && cancel->status != 409)) ++failures;  // 409: it completed first
      }
    });
  for (auto& t : clients) t.join();
  EXPECT_EQ(failures.load(), 0);
  ASSERT_EQ(submitted.size(), 60u);
  ASSERT_TRUE(WaitFor([&] { return Status(id) == "completed"; }, 180)) << Status(id);
  ExpectExactlyOnce(id, 40);
  auto s = evogait::store::Store::Open(db_);
  std::set<std::int64_t> distinct(submitted.begin(), submitted.end());
  EXPECT_EQ(distinct.size(), 60u);
  ASSERT_TRUE(WaitFor([&] {
    for (auto e : submitted) {
      const auto st = Status(e);
      if (st != "cancelled" && st != "completed") return false;
    }
    return true;
  }, 120));
  for (auto e : submitted) {
    const auto row = s->GetExperiment(e);
    ASSERT_TRUE(row);
    if (row->status == evogait::store::ExperimentStatus::kCompleted) ExpectExactlyOnce(e, 2);
  }
  EXPECT_EQ(evogait::experiment::Summary(*s, id)["best"]["fitness"], Reference(c)["fitness"]);
  std::printf("[ info ] %d answers 503 (retried) among the 120 writes\n", busy.load());
}

// Two experiments at once share the workers: both make progress and both complete.
TEST_F(Distributed, ExperimentsShareTheWorkers) {
  const auto first = Submit(Config(6, 3));
  auto c = Config(6, 3);
  c.seed = 22;
  const auto second = Submit(c);
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
  ServiceProcess a("evogait-simulator", {"--threads", "1", "--id", "only"}, Log("only"));
  // While the first is not finished, the second must already have stored evaluations.
  ASSERT_TRUE(WaitFor([&] { return Stored(first) >= 6 || Status(first) == "completed"; }, 120));
  EXPECT_GT(Stored(second), 0);
  ASSERT_TRUE(WaitFor([&] { return Status(first) == "completed" && Status(second) == "completed"; }, 180));
  ExpectExactlyOnce(first, 18);
  ExpectExactlyOnce(second, 18);
}

// A worker id is the worker filter's parameter, which discovery carries: one longer than 200
// bytes might get no request at all, so the simulator refuses it at the start.
TEST_F(Distributed, AWorkerIdLongerThanDiscoveryCarriesIsRefused) {
  // Bounded and on the test's own domain, in case the check regresses and the worker runs.
  const RunResult r = RunCommand(
      "timeout 20 env FASTRTPS_DEFAULT_PROFILES_FILE=" + std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) +
      "/config/dds/loopback.xml EVOGAIT_DDS_DOMAIN=" + std::to_string(TestDomain()) + " " +
      BinDir() + "/evogait-simulator --threads 1 --id " + std::string(201, 'w'));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("at most 200 bytes, not 201"), std::string::npos) << r.err;
}

// "cache" marks the evaluations an experiment copied instead of simulating: no worker may be
// called that.
TEST_F(Distributed, TheCacheWorkerIdIsRefused) {
  const RunResult r = RunCommand(
      "timeout 20 env FASTRTPS_DEFAULT_PROFILES_FILE=" + std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) +
      "/config/dds/loopback.xml EVOGAIT_DDS_DOMAIN=" + std::to_string(TestDomain()) + " " +
      BinDir() + "/evogait-simulator --threads 1 --id cache");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("\"cache\" is reserved"), std::string::npos) << r.err;
}

// SIGTERM stops every service cleanly (exit 0) while they exchange heartbeats; no listener
// runs after its reader is gone.
TEST_F(Distributed, ServicesStopCleanlyOnSigterm) {
  for (int round = 0; round < 3; ++round) {
    ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
    ServiceProcess worker("evogait-simulator", {"--threads", "1", "--id", "w" + std::to_string(round)}, Log("worker"));
    ServiceProcess gateway("evogait-gateway", {"--db", db_, "--port", "0"}, Log("gateway"));
    std::this_thread::sleep_for(std::chrono::milliseconds(700 + 300 * round));
    EXPECT_EQ(evolution.Terminate(), 0);
    EXPECT_EQ(worker.Terminate(), 0);
    EXPECT_EQ(gateway.Terminate(), 0);
  }
}

}  // namespace
