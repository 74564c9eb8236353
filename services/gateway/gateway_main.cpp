// evogait-gateway: the HTTP/JSON API (/api/v1) over the experiment database and the simulator
// farm.
//   evogait-gateway --db FILE.sqlite [--port 8080] [--bind 127.0.0.1] [--token T]
//                   [--local-threads N]
// --local-threads runs one-off evaluations in this process instead of on the DDS farm.
// The token may also come from EVOGAIT_API_TOKEN.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "api.h"
#include "dds_farm.h"
#include "evogait/common/error.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }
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
  try {
    std::unique_ptr<evogait::gateway::Farm> farm;
    if (local_threads > 0) {
      farm = std::make_unique<evogait::gateway::LocalFarm>(
          evogait::sim::SimModel::LoadFile(evogait::sim::SimModel::DefaultUrdfPath()), local_threads, "gateway-local");
    } else {
      farm = std::make_unique<evogait::gateway::DdsFarm>();
    }
    evogait::gateway::Gateway gateway(options, *farm);
    gateway.Start();
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    std::cerr << "evogait-gateway: listening on http://" << options.bind_address << ":" << gateway.port() << "/api/v1\n";
    while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    gateway.Stop();
    return 0;
  } catch (const evogait::Error& e) {
    std::cerr << "evogait-gateway: " << e.what() << "\n";
    return e.code() == evogait::ErrorCode::kInvalidArgument ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "evogait-gateway: unexpected error: " << e.what() << "\n";
    return 1;
  }
}
