// evogait-gateway: the HTTP/JSON API (/api/v1) over the experiment database and the simulator
// farm.
//   evogait-gateway --db FILE.sqlite [--port 8080] [--bind 127.0.0.1] [--token T]
//                   [--threads N] [--evaluation-timeout S] [--log-level L] [--local-threads N]
// --local-threads (only in a build with -DEVOGAIT_GATEWAY_LOCAL=ON) runs one-off evaluations
// in this process instead of on the DDS farm. The token may also come from EVOGAIT_API_TOKEN.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>

#include <spdlog/spdlog.h>

#include "api.h"
#include "evogait/common/data_dir.h"
#include "evogait/common/error.h"
#include "evogait/robot/robot_model.h"
#include "evogait/store/store.h"
#include "dds_farm.h"
#include "evogait/service/cli.h"
#include "evogait/service/run_app.h"
#ifdef EVOGAIT_GATEWAY_LOCAL
#include "local_farm.h"
#endif

namespace {

// The gateway and its farm as an App for service::RunApp: serves until stopped.
class GatewayApp {
 public:
  GatewayApp(const evogait::gateway::GatewayOptions& options, std::unique_ptr<evogait::gateway::Farm> farm)
      : farm_(std::move(farm)), gateway_(options, *farm_), bind_(options.bind_address), db_(options.db_path) {}
  void Run() {
    // A database that is read-only, corrupt or newer than this program stops the gateway at
    // the start with a message naming the file; one that cannot be opened yet (its folder is
    // missing) only makes /healthz and the routes answer 503 until it can.
    try {
      evogait::store::Store::Open(db_);
    } catch (const evogait::Error& e) {
      if (e.code() == evogait::ErrorCode::kFailedPrecondition) throw;
      spdlog::warn("{}", e.what());
    }
    gateway_.Start();
    spdlog::info("listening on http://{}:{}/api/v1", bind_, gateway_.port());
    while (!stop_) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    gateway_.Stop();
  }
  void Stop() { stop_ = true; }

 private:
  std::unique_ptr<evogait::gateway::Farm> farm_;
  evogait::gateway::Gateway gateway_;
  std::string bind_;
  std::string db_;
  std::atomic<bool> stop_{false};
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"evogait-gateway: HTTP API for experiments, results and the simulator farm"};
  evogait::gateway::GatewayOptions options;
  std::string log_level = "info";
  if (const char* t = std::getenv("EVOGAIT_API_TOKEN")) options.bearer_token = t;
  cli.add_option("--db", options.db_path, "SQLite database file (created if missing)")->required();
  cli.add_option("--port", options.port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  cli.add_option("--bind", options.bind_address, "address to bind")->capture_default_str();
  cli.add_option("--token", options.bearer_token, "bearer token required by POST and DELETE endpoints");
  if (const char* web = std::getenv("EVOGAIT_WEB")) {
    options.web_dir = web;
  } else {
    try {
      options.web_dir = evogait::DataPath("web").string();
    } catch (const evogait::Error&) {  // no data folder: the dashboard answers 404 with how to build it
    }
  }
  cli.add_option("--web", options.web_dir, "the dashboard's built files, served at / (EVOGAIT_WEB)")->capture_default_str();
  options.model_path = evogait::robot::DefaultUrdfPath();
  cli.add_option("--model", options.model_path, "robot URDF, for the joint limits of exports (EVOGAIT_MODEL)")
      ->capture_default_str();
  cli.add_option("--threads", options.threads, "HTTP server threads (each open connection being read holds one)")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  double evaluation_timeout_s = 120;  // how long an on-demand trial may take on the farm
  cli.add_option("--evaluation-timeout", evaluation_timeout_s, "seconds POST /evaluations waits")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cli.add_option("--max-on-demand", options.max_on_demand_simulations,
                 "simulations run on demand at once (evaluations, crosschecks, trajectory replays); more get 429")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cli.add_option("--db-busy-timeout", options.db_busy_timeout_s,
                 "seconds a request waits for another writer's lock on the database before it answers 503")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  int local_threads = 0;
#ifdef EVOGAIT_GATEWAY_LOCAL
  cli.add_option("--local-threads", local_threads, "evaluate POST /evaluations in-process on N threads instead of DDS")
      ->check(CLI::Range(0, 256));
#endif
  evogait::service::AddLogLevelOption(cli, log_level);
  if (auto code = evogait::service::ParseCommandLine(cli, argc, argv)) return *code;
  evogait::service::SetupLogging("evogait-gateway", log_level);
  if (options.bind_address != "127.0.0.1" && options.bind_address != "localhost" && options.bearer_token.empty()) {
    spdlog::warn("bound to {} without a bearer token; anyone who can reach it can submit experiments (use --token)",
                 options.bind_address);
  }
  return evogait::service::RunApp<GatewayApp>("evogait-gateway", [&] {
    std::unique_ptr<evogait::gateway::Farm> farm;
#ifdef EVOGAIT_GATEWAY_LOCAL
    if (local_threads > 0)
      farm = std::make_unique<evogait::gateway::LocalFarm>(
          evogait::sim::SimModel::LoadFile(options.model_path), local_threads, "gateway-local");
#endif
    if (!farm) farm = std::make_unique<evogait::gateway::DdsFarm>(evaluation_timeout_s);
    (void)local_threads;
    return std::make_unique<GatewayApp>(options, std::move(farm));
  });
}
