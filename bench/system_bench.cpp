// Whole-system figures with real processes on loopback DDS:
//  1. evaluations/s of the same experiment (same seed, so the same genomes) run by the
//     in-process runner on N threads and by the evolution service with N simulator processes
//     of one thread each, N = 1 and 2; the ratio is the distributed system's efficiency;
//  2. dispatch overhead per evaluation: the same comparison with 10 ms trials;
//  3. gateway latency (p50/p99) of GET endpoints on a database of 100k evaluations;
//  4. (--ga-generations G) the scaling from one core to two of a full GA experiment (population
//     20 from the standing stance, 10 s trials), in-process and through DDS, and
//     its two factors: the share of the workers' time the schedule fills with trials, and a
//     trial's wall time on two busy cores against one.
//   system_bench [--evaluations 200] [--gateway-rows 100000] [--requests 500] [--ga-generations 0]
#include <sqlite3.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "../tests/services/service_process.h"
#include "evogait/experiment/runner.h"
#include "evogait/local_evaluator/local_evaluator.h"
// After Eigen: httplib pulls in <resolv.h>, whose _res macro breaks Eigen headers.
#include <httplib.h>

using namespace evogait;
namespace fs = std::filesystem;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

experiment::ExperimentConfig Config(int evaluations, double duration_s) {
  experiment::ExperimentConfig c;
  c.name = "system-bench";
  c.algorithm = "random";  // no elites: every genome is simulated
  c.population_size = 20;
  c.generations = evaluations / 20;
  c.seed = 99;
  c.initial = "stance";
  c.trial.duration_s = duration_s;
  return c;
}

std::int64_t Submit(const std::string& db, const experiment::ExperimentConfig& c) {
  auto s = store::Store::Open(db);
  return s->CreateExperiment(c.name, c.algorithm, experiment::ToJson(c).dump(), 99,
                             experiment::PlannedEvaluations(c));
}

// What one run measured, from the first to the last stored evaluation (start-up excluded on both
// sides): the same measure for the in-process runner and the distributed system.
struct Run {
  double rate = 0;          // evaluations per second
  double busy_share = 0;    // the share of the workers' time spent in trials
  double mean_trial_s = 0;  // mean wall time of a simulated (not cached) trial
};

Run StoredRun(const std::string& db, std::int64_t id, int workers) {
  auto s = store::Store::Open(db);
  store::EvaluationQuery q;
  q.limit = 1000000;
  const auto rows = s->Evaluations(id, q);
  auto ts = [](const std::string& t) {
    std::tm tm{};
    double sec = 0;
    sscanf(t.c_str(), "%d-%d-%dT%d:%d:%lfZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
           &tm.tm_min, &sec);
    return tm.tm_mday * 86400.0 + tm.tm_hour * 3600.0 + tm.tm_min * 60.0 + sec;
  };
  Run r;
  if (rows.size() < 2) return r;
  // The rate counts the evaluations after the first stored one, over the time from it to the
  // last. The share counts every trial, over the time from the start of the first (its stored
  // time less its wall time) to the last result, so that it cannot exceed 100 %.
  double first = ts(rows.front().created_at), last = first, start = first, busy = 0;
  int simulated = 0;
  for (const auto& row : rows) {
    first = std::min(first, ts(row.created_at));
    last = std::max(last, ts(row.created_at));
    if (row.worker == kCachedWorker) continue;
    start = std::min(start, ts(row.created_at) - row.wall_time_s);
    busy += row.wall_time_s;
    ++simulated;
  }
  if (last <= first || simulated == 0) return r;
  r.rate = static_cast<double>(rows.size() - 1) / (last - first);
  r.busy_share = busy / (workers * (last - start));
  r.mean_trial_s = busy / simulated;
  return r;
}

Run LocalRun(const fs::path& dir, const experiment::ExperimentConfig& c, int threads) {
  const std::string db = (dir / ("local-" + std::to_string(threads) + "-" +
                                 std::to_string(c.trial.duration_s) + ".sqlite"))
                             .string();
  const auto id = Submit(db, c);
  auto s = store::Store::Open(db);
  experiment::LocalEvaluator ev(sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath()), threads,
                                "local");
  experiment::RunExperiment(*s, id, ev);
  return StoredRun(db, id, threads);
}

Run DistributedRun(const fs::path& dir, const experiment::ExperimentConfig& c, int workers) {
  const std::string db = (dir / ("dist-" + std::to_string(workers) + "-" +
                                 std::to_string(c.trial.duration_s) + ".sqlite"))
                             .string();
  store::Store::Open(db);
  std::vector<std::unique_ptr<ServiceProcess>> sims;
  for (int i = 0; i < workers; ++i)
    sims.push_back(std::make_unique<ServiceProcess>(
        "evogait-simulator",
        std::vector<std::string>{"--threads", "1", "--id", "bench-" + std::to_string(i)},
        (dir / "sim.log").string()));
  ServiceProcess evolution("evogait-evolution", {"--db", db, "--poll", "0.05"},
                           (dir / "evolution.log").string());
  std::this_thread::sleep_for(std::chrono::seconds(2));  // discovery
  const auto id = Submit(db, c);
  double t0 = 0;
  WaitFor(
      [&] {
        auto s = store::Store::Open(db);
        const auto row = s->GetExperiment(id);
        if (t0 == 0 && row->status == store::ExperimentStatus::kRunning) t0 = Now();
        return row->status == store::ExperimentStatus::kCompleted;
      },
      3600);
  (void)t0;
  return StoredRun(db, id, workers);
}

experiment::ExperimentConfig GaConfig(int generations) {
  experiment::ExperimentConfig c;
  c.name = "system-bench-ga";
  c.algorithm = "ga";
  c.population_size = 20;
  c.generations = generations;
  c.seed = 5;
  c.initial = "stance";
  return c;
}

double Quantile(std::vector<double> ms, double q) {
  std::sort(ms.begin(), ms.end());
  return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))];
}

// Runs `sql` (the statements a route runs, separated by ';') to completion on one connection.
double TimeSql(sqlite3* h, const std::string& sql) {
  const double t0 = Now();
  const char* tail = sql.c_str();
  while (tail && *tail) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(h, tail, -1, &st, &tail) != SQLITE_OK) {
      std::fprintf(stderr, "bad SQL: %s\n", sqlite3_errmsg(h));
      return -1;
    }
    if (!st) break;
    while (sqlite3_step(st) == SQLITE_ROW) {
    }
    sqlite3_finalize(st);
  }
  return 1000.0 * (Now() - t0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"system benchmark"};
  int evaluations = 200, gateway_rows = 100000, requests = 500;
  app.add_option("--evaluations", evaluations);
  app.add_option("--gateway-rows", gateway_rows);
  app.add_option("--requests", requests);
  int ga_generations = 0;
  app.add_option("--ga-generations", ga_generations,
                 "also the GA scaling table, with this many generations");
  int ga_repetitions = 3;
  app.add_option("--ga-repetitions", ga_repetitions, "interleaved runs of each GA setup (medians)")
      ->check(CLI::Range(1, 20));
  bool skip_throughput = false;
  app.add_flag("--skip-throughput", skip_throughput, "no throughput table");
  bool skip_gateway = false;
  app.add_flag("--skip-gateway", skip_gateway, "no gateway latency table");
  CLI11_PARSE(app, argc, argv);
  const fs::path dir =
      fs::temp_directory_path() / ("evogait-system-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);

  if (!skip_throughput)
    std::printf(
        "| setup | 10 s trials: eval/s | efficiency vs in-process | 10 ms trials: eval/s "
        "|\n|---|---|---|---|\n");
  for (int n : {1, 2}) {
    if (skip_throughput) break;
    const double local = LocalRun(dir, Config(evaluations, 10.0), n).rate;
    const double dist = DistributedRun(dir, Config(evaluations, 10.0), n).rate;
    const double local_short = LocalRun(dir, Config(evaluations * 5, 0.01), n).rate;
    const double dist_short = DistributedRun(dir, Config(evaluations * 5, 0.01), n).rate;
    std::printf("| in-process, %d thread(s) | %.2f | 100 %% | %.1f |\n", n, local, local_short);
    std::printf("| evolution service + %d simulator process(es) | %.2f | %.1f %% | %.1f |\n", n,
                dist, 100.0 * dist / local, dist_short);
    std::printf("| dispatch overhead per evaluation, %d worker(s) | | | %.2f ms |\n", n,
                1000.0 * (1.0 / dist_short - 1.0 / local_short));
    std::fflush(stdout);
  }

  if (ga_generations > 0) {
    // Interleaved repetitions and medians: one machine drifts by 15 % within minutes.
    const auto c = GaConfig(ga_generations);
    struct Side {
      std::vector<Run> one, two;
    } local, dist;
    for (int r = 0; r < ga_repetitions; ++r) {
      local.one.push_back(LocalRun(dir, c, 1));
      local.two.push_back(LocalRun(dir, c, 2));
      dist.one.push_back(DistributedRun(dir, c, 1));
      dist.two.push_back(DistributedRun(dir, c, 2));
    }
    // Each repetition's own ratio (its 1- and 2-core runs are minutes apart, not tens of
    // minutes), and their median. The ratio is about the product of two factors, given apart in
    // the second table: how much of the workers' time the schedule fills with trials (2 x the
    // 2-core share over the 1-core share), and a trial's speed when both cores are busy against
    // one (its 1-core wall time over its 2-core one: the machine's state between the two runs,
    // and the cores' contention). Not exactly: the share's time span includes the first trial.
    struct Figures {
      std::string runs;
      double median_one = 0, median_two = 0, ratio = 0;
      double share_one = 0, share_two = 0, schedule = 0, trial_speed = 0;
    };
    auto figures = [&](const Side& side) {
      Figures f;
      std::vector<double> one, two, ratio, share_one, share_two, schedule, trial_speed;
      for (std::size_t r = 0; r < side.one.size(); ++r) {
        const Run &a = side.one[r], &b = side.two[r];
        one.push_back(a.rate);
        two.push_back(b.rate);
        ratio.push_back(a.rate > 0 ? b.rate / a.rate : 0);
        share_one.push_back(a.busy_share);
        share_two.push_back(b.busy_share);
        schedule.push_back(a.busy_share > 0 ? 2.0 * b.busy_share / a.busy_share : 0);
        trial_speed.push_back(b.mean_trial_s > 0 ? a.mean_trial_s / b.mean_trial_s : 0);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.2f", r ? ", " : "", ratio.back());
        f.runs += buf;
      }
      f.median_one = Quantile(one, 0.5);
      f.median_two = Quantile(two, 0.5);
      f.ratio = Quantile(ratio, 0.5);
      f.share_one = Quantile(share_one, 0.5);
      f.share_two = Quantile(share_two, 0.5);
      f.schedule = Quantile(schedule, 0.5);
      f.trial_speed = Quantile(trial_speed, 0.5);
      return f;
    };
    const Figures fl = figures(local), fd = figures(dist);
    std::printf(
        "\n| GA, population 20, %d generations, 10 s trials (%d interleaved runs) | 1 core: eval/s "
        "(median) | "
        "2 cores: eval/s (median) | 2 / 1 in each run | **median of 2 / 1** "
        "|\n|---|---|---|---|---|\n",
        ga_generations, ga_repetitions);
    std::printf("| in-process (threads) | %.2f | %.2f | %s | **%.2f** |\n", fl.median_one,
                fl.median_two, fl.runs.c_str(), fl.ratio);
    std::printf("| evolution service + simulator processes | %.2f | %.2f | %s | **%.2f** |\n",
                fd.median_one, fd.median_two, fd.runs.c_str(), fd.ratio);
    std::printf(
        "\n| the same runs (medians) | workers' time in trials: 1 core | 2 cores | schedule's "
        "scaling: 2 x share on 2 / share on 1 | a trial's speed: 1-core wall time / 2-core |\n"
        "|---|---|---|---|---|\n");
    std::printf("| in-process (threads) | %.1f %% | %.1f %% | %.3f | %.3f |\n",
                100.0 * fl.share_one, 100.0 * fl.share_two, fl.schedule, fl.trial_speed);
    std::printf("| evolution service + simulator processes | %.1f %% | %.1f %% | %.3f | %.3f |\n",
                100.0 * fd.share_one, 100.0 * fd.share_two, fd.schedule, fd.trial_speed);
    std::fflush(stdout);
  }

  if (skip_gateway) {
    if (!std::getenv("EVOGAIT_BENCH_KEEP")) fs::remove_all(dir);
    return 0;
  }
  // Gateway latency on a large database.
  const std::string db = (dir / "gateway.sqlite").string();
  {
    auto s = store::Store::Open(db);
    auto c = Config(20, 10.0);
    c.population_size = 100;
    c.generations = gateway_rows / 100;
    const auto id = s->CreateExperiment("big", "ga", experiment::ToJson(c).dump(), 1, gateway_rows);
    sqlite3* h = nullptr;
    sqlite3_open(db.c_str(), &h);
    sqlite3_exec(h, "BEGIN", nullptr, nullptr, nullptr);
    for (int i = 0; i < gateway_rows; ++i) {
      const std::string sql =
          "INSERT INTO evaluations (experiment_id, generation, individual, frequency_hz, "
          "hip_pitch_amplitude_deg, hip_pitch_offset_deg, knee_pitch_amplitude_deg, "
          "knee_pitch_phase_rad, knee_pitch_offset_deg, ankle_pitch_amplitude_deg, "
          "ankle_pitch_phase_rad, ankle_pitch_offset_deg, swing_amplitude, distance_m, speed_mps, "
          "lateral_deviation_m, accumulated_deviation_m, fell, fall_time_s, gait_time_s, "
          "max_tilt_deg, min_torso_height_m, fitness, sim_time_s, wall_time_s, worker) VALUES (" +
          std::to_string(id) + "," + std::to_string(i / 100) + "," + std::to_string(i % 100) +
          ",1,10,-20,10,0,40,5,0,-20,30," + std::to_string((i * 7919) % 1000 / 1000.0) +
          ",0.1,0.01,0.01," + std::to_string(i % 3 == 0) + ",-1,10,5,0.3," +
          std::to_string((i * 104729) % 10007 / 10007.0) + ",11,0.3,'bench')";
      sqlite3_exec(h, sql.c_str(), nullptr, nullptr, nullptr);
    }
    for (int g = 0; g < gateway_rows / 100; ++g)
      sqlite3_exec(h,
                   ("INSERT INTO generations VALUES (" + std::to_string(id) + "," +
                    std::to_string(g) + ",0.9,0.5,0.1,0.2,100,'2026-01-01')")
                       .c_str(),
                   nullptr, nullptr, nullptr);
    // Running, so that GET /experiments/1 computes the recent rate and the ETA: the heavy path.
    sqlite3_exec(h,
                 "UPDATE experiments SET status = 'running', started_at = '2026-01-01T00:00:00Z'",
                 nullptr, nullptr, nullptr);
    sqlite3_exec(h, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_close(h);
  }
  ServiceProcess gateway("evogait-gateway", {"--db", db, "--port", "18777"},
                         (dir / "gateway.log").string());
  httplib::Client cli("127.0.0.1", 18777);
  if (!WaitFor([&] { return static_cast<bool>(cli.Get("/api/v1/healthz")); }, 30)) {
    std::fprintf(stderr, "the gateway did not start; see %s\n",
                 (dir / "gateway.log").string().c_str());
    return 1;
  }
  // Each route beside the SQL it runs, timed directly on one connection in the same run: the
  // gap is the gateway's own cost (HTTP, JSON, the connection pool).
  const std::string ev_cols = "SELECT * FROM evaluations WHERE experiment_id = 1";
  struct Route {
    std::string path, sql;
  };
  const std::vector<Route> routes = {
      {"/api/v1/experiments/1",
       "SELECT * FROM experiments WHERE id = 1; "
       "WITH recent AS (SELECT julianday(created_at) * 86400.0 AS t FROM evaluations WHERE "
       "experiment_id = 1 "
       "ORDER BY id DESC LIMIT 2000) SELECT COUNT(*), MIN(t), MAX(t) FROM recent WHERE t >= "
       "(SELECT MAX(t) FROM recent) - 60"},
      {"/api/v1/experiments",
       "SELECT * FROM experiments ORDER BY id DESC LIMIT 50; SELECT COUNT(*) FROM experiments"},
      {"/api/v1/experiments/1/best", "SELECT * FROM experiments WHERE id = 1; " + ev_cols +
                                         " ORDER BY fitness DESC, id ASC LIMIT 1"},
      {"/api/v1/experiments/1/evaluations?sort=fitness&order=desc&limit=100",
       "SELECT * FROM experiments WHERE id = 1; " + ev_cols +
           " ORDER BY fitness DESC, id ASC LIMIT 100"},
      {"/api/v1/experiments/1/evaluations?generation=500&limit=100",
       "SELECT * FROM experiments WHERE id = 1; SELECT COUNT(*) FROM evaluations WHERE "
       "experiment_id = 1 AND generation = 500; " +
           ev_cols + " AND generation = 500 ORDER BY id ASC LIMIT 100"},
      {"/api/v1/experiments/1/generations",
       "SELECT * FROM experiments WHERE id = 1; SELECT * FROM generations WHERE experiment_id = 1 "
       "ORDER BY generation"},
      {"/api/v1/workers", ""},
      {"/api/v1/healthz", "PRAGMA user_version"},
  };
  sqlite3* h = nullptr;
  sqlite3_open(db.c_str(), &h);
  std::printf(
      "\n| GET (%d evaluations) | p50 ms | p99 ms | its SQL alone: p50 ms | p99 ms "
      "|\n|---|---|---|---|---|\n",
      gateway_rows);
  for (const auto& route : routes) {
    std::vector<double> http_ms, sql_ms;
    for (int i = 0; i < requests; ++i) {
      const double t0 = Now();
      auto r = cli.Get(route.path);
      http_ms.push_back(1000.0 * (Now() - t0));
      if (!r || r->status != 200) {
        std::fprintf(stderr, "%s: %d\n", route.path.c_str(), r ? r->status : -1);
        break;
      }
      if (!route.sql.empty())
        sql_ms.push_back(TimeSql(h, route.sql));  // interleaved with the HTTP requests
    }
    if (sql_ms.empty())
      std::printf("| `%s` | %.2f | %.2f | – | – |\n", route.path.c_str() + 7,
                  Quantile(http_ms, 0.5), Quantile(http_ms, 0.99));
    else
      std::printf("| `%s` | %.2f | %.2f | %.2f | %.2f |\n", route.path.c_str() + 7,
                  Quantile(http_ms, 0.5), Quantile(http_ms, 0.99), Quantile(sql_ms, 0.5),
                  Quantile(sql_ms, 0.99));
    std::fflush(stdout);
  }
  sqlite3_close(h);
  if (!std::getenv("EVOGAIT_BENCH_KEEP")) fs::remove_all(dir);
  return 0;
}
