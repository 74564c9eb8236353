// evogait-gateway: the HTTP/JSON API (/api/v1) over the experiment database and the simulator
// farm.
//   evogait-gateway --db FILE.sqlite [--port 8080] [--bind 127.0.0.1] [--token T]
//                   [--local-threads N]
// --local-threads runs one-off evaluations in this process instead of on the DDS farm.
// The token may also come from EVOGAIT_API_TOKEN.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "api.h"
#include "dds_farm.h"
#include "evogait/service/run_app.h"

namespace {

// The gateway and its farm as an App for service::RunApp: serves until stopped.
class GatewayApp {
 public:
  GatewayApp(const evogait::gateway::GatewayOptions& options, std::unique_ptr<evogait::gateway::Farm> farm)
      : farm_(std::move(farm)), gateway_(options, *farm_), bind_(options.bind_address) {}
  void Run() {
    gateway_.Start();
    std::cerr << "evogait-gateway: listening on http://" << bind_ << ":" << gateway_.port() << "/api/v1\n";
    while (!stop_) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    gateway_.Stop();
  }
  void Stop() { stop_ = true; }

 private:
  std::unique_ptr<evogait::gateway::Farm> farm_;
  evogait::gateway::Gateway gateway_;
  std::string bind_;
  std::atomic<bool> stop_{false};
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"evogait-gateway: HTTP API for experiments, results and the simulator farm"};
  evogait::gateway::GatewayOptions options;
  int local_threads = 0;
  if (const char* t = std::getenv("EVOGAIT_API_TOKEN")) options.bearer_token = t;
  cli.add_option("--db", options.db_path, "SQLite database file (created if missing)")->required();
  cli.add_option("--port", options.port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  cli.add_option("--bind", options.bind_address, "address to bind")->capture_default_str();
  cli.add_option("--token", options.bearer_token, "bearer token required by POST endpoints");
  cli.add_option("--local-threads", local_threads, "evaluate POST /evaluations in-process on N threads instead of DDS")
      ->check(CLI::Range(0, 256));
  cli.add_option("--evaluation-timeout", options.evaluation_timeout_s, "seconds POST /evaluations waits")->capture_default_str();
  CLI11_PARSE(cli, argc, argv);
  if (options.bind_address != "127.0.0.1" && options.bind_address != "localhost" && options.bearer_token.empty()) {
    std::cerr << "evogait-gateway: warning: bound to " << options.bind_address
              << " without a bearer token; anyone who can reach it can submit experiments (use --token)\n";
  }
  return evogait::service::RunApp<GatewayApp>("evogait-gateway", [&] {
    std::unique_ptr<evogait::gateway::Farm> farm;
    if (local_threads > 0) {
      farm = std::make_unique<evogait::gateway::LocalFarm>(
          evogait::sim::SimModel::LoadFile(evogait::sim::SimModel::DefaultUrdfPath()), local_threads, "gateway-local");
    } else {
      farm = std::make_unique<evogait::gateway::DdsFarm>();
    }
    return std::make_unique<GatewayApp>(options, std::move(farm));
  });
}
