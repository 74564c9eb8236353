// evogait-simulator: a stateless simulator worker on the DDS domain.
//   evogait-simulator [--threads N] [--id NAME] [--model FILE.urdf]
// DDS transports and discovery come from FASTRTPS_DEFAULT_PROFILES_FILE (config/dds/*.xml).
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <thread>

#include "evogait/common/error.h"
#include "worker_app.h"

namespace {
std::atomic<evogait::simulator::WorkerApp*> g_app{nullptr};
void OnSignal(int) {
  if (auto* app = g_app.load()) app->Stop();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"evogait-simulator: a simulator worker on the DDS domain"};
  evogait::simulator::WorkerConfig config;
  config.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string model_path = evogait::sim::SimModel::DefaultUrdfPath();
  cli.add_option("--threads", config.threads, "trials run at once (default: the cores)")->check(CLI::Range(1, 256));
  cli.add_option("--id", config.worker_id, "worker id (default: <host>-<pid>)");
  cli.add_option("--model", model_path, "robot URDF")->capture_default_str();
  CLI11_PARSE(cli, argc, argv);
  try {
    evogait::simulator::WorkerApp app(config, evogait::sim::SimModel::LoadFile(model_path));
    g_app = &app;
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    app.Run();
    g_app = nullptr;
    return 0;
  } catch (const evogait::Error& e) {
    std::cerr << "evogait-simulator: " << e.what() << "\n";
    return e.code() == evogait::ErrorCode::kInvalidArgument ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "evogait-simulator: unexpected error: " << e.what() << "\n";
    return 1;
  }
}
